#include "runtime/stage_runner.hpp"

#include <algorithm>
#include <chrono>

namespace anygeo {

StageRunner::StageRunner(const Subdivision& subdivision, const FaceAttributes& attributes,
                         std::unique_ptr<Expander> expander, Unmatched unmatched, int generations)
    : expander_(std::move(expander)),
      dispatcher_(subdivision, attributes, *expander_, unmatched),
      last_(generations),
      seconds_(generations + 1) {
  a_.keep_generations(attributes.generations);
  b_.keep_generations(attributes.generations);
}

void consume_level(int generation, const Level& level, Sink& sink) {
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
    if (level[size].count()) sink.consume(generation, level[size], 0, level[size].count());
  sink.level_done(generation);
}

std::uint64_t StageRunner::run(const LooseFace& root, int from, int to, Sink& sink, bool consume_last) {
  Level* current = &a_;
  Level* next = &b_;
  current->clear();
  (*current)[static_cast<int>(root.corners.size())].append(root);
  // The last level goes to a sink that can take it so as it is made, while it is in cache.
  const bool consume_as_made = consume_last && sink.takes_sizes_interleaved();
  for (int g = from; g < to; ++g) {
    consume_level(g, *current, sink);
    next->clear();
    Sink* made = consume_as_made && g + 1 == to ? &sink : nullptr;
    const auto start = std::chrono::steady_clock::now();
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (const FaceBatch& batch = (*current)[size]; batch.count())
        dispatcher_.advance(batch, 0, batch.count(), g, g + 1 == last_, *next, made);
    if (made) made->level_done(g + 1);
    sink.replaced(g, dispatcher_.take_nodes());
    seconds_[g + 1] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::swap(current, next);
  }
  if (consume_last && (!consume_as_made || from == to)) consume_level(to, *current, sink);
  current_ = current;
  return current->face_count() + dispatcher_.take_made();
}

}  // namespace anygeo
