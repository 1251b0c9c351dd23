#include "runtime/scheduler.hpp"

#include <algorithm>
#include <chrono>

namespace anygeo {

Scheduler::Scheduler(const Subdivision& subdivision, Expander& expander, RunOptions options)
    : subdivision_(subdivision), expander_(expander), options_(options), levels_(options.generations + 1) {}

void Scheduler::run(FaceSink& sink) {
  sink_ = &sink;
  seconds_.assign(options_.generations + 1, 0.0);
  for (const Face& face : subdivision_.start) levels_[0][static_cast<int>(face.size())].append(face);
  drain(0, true);
  sink_ = nullptr;
}

// Applies the rule (or the unmatched policy) to one slice of at most kVectorLanes faces.
void Scheduler::advance(const FaceBatch& batch, std::size_t begin, std::size_t count, Level& next) {
  const RuleProgram* rule = subdivision_.rule(batch.size());
  if (!rule) {
    if (options_.unmatched == Unmatched::keep) next[batch.size()].append(batch, begin, count);
    return;
  }
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
    if (rule->children_by_size[size]) next[size].reserve(next[size].count() + count * rule->children_by_size[size]);
  expander_.expand(batch, begin, count, next);
}

// Passes generation g's faces to the sink and expands them. Unless `final`, only whole vectors
// are taken, and the rest waits for more faces from the parent generation; the last generation
// is taken whole, since nothing is expanded from it.
void Scheduler::drain(int g, bool final) {
  Level& level = levels_[g];
  const bool last = g == options_.generations;
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size) {
    FaceBatch& batch = level[size];
    const std::size_t take = final || last ? batch.count() : batch.count() / kVectorLanes * kVectorLanes;
    if (take == 0) continue;
    sink_->consume(g, batch, 0, take);
    if (!last) {
      for (std::size_t begin = 0; begin < take; begin += kVectorLanes) {
        const auto start = std::chrono::steady_clock::now();
        advance(batch, begin, std::min(kVectorLanes, take - begin), levels_[g + 1]);
        seconds_[g + 1] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        drain(g + 1, false);
      }
    }
    batch.drop_front(take);
  }
  if (final && !last) drain(g + 1, true);
}

}  // namespace anygeo
