#include "runtime/dispatch.hpp"

#include <algorithm>

namespace anygeo {
// Slices of at most kVectorLanes lanes, which is what an expander and a guard run over.
template <typename Fn>
static void by_slices(std::size_t begin, std::size_t count, Fn fn) {
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes)
    fn(at, std::min(kVectorLanes, begin + count - at));
}

static bool any_guarded(const Subdivision& subdivision) {
  return std::any_of(subdivision.rules.begin(), subdivision.rules.end(),
                     [](const RuleProgram& r) { return r.guarded(); });
}

Dispatcher::Dispatcher(const Subdivision& subdivision, const FaceAttributes& attributes, Expander& expander,
                       Unmatched unmatched)
    : subdivision_(subdivision),
      expander_(expander),
      unmatched_(unmatched),
      gathered_(attributes),
      of_last_{.materials = attributes.materials, .generations = attributes.generations},
      of_made_{.origins = false},
      guards_(any_guarded(subdivision) ? std::make_unique<Vm>(subdivision) : nullptr),
      holds_(kVectorLanes) {
  for (const RuleProgram& rule : subdivision.rules) {
    std::vector<int>& sizes = child_sizes_.emplace_back();
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (rule.children_by_size[size]) sizes.push_back(size);
    reads_.push_back({attributes_read(rule.code), attributes_read(rule.guard_code)});
  }
}

void Dispatcher::advance(const FaceBatch& batch, std::size_t begin, std::size_t count, int generation, bool last,
                         Level& next, Sink* made) {
  written_ = made ? &of_made_ : last ? &of_last_ : &gathered_;
  made_ = made;
  made_generation_ = generation + 1;
  // Without labels or keep the target plane is not kept up to date: every face goes by size.
  if (!gathered_.targets) return route(kBySize, batch, begin, count, generation, next);
  const std::uint32_t* target = batch.target() + begin;
  const std::uint32_t first = target[0];
  if (std::all_of(target + 1, target + count, [first](std::uint32_t t) { return t == first; }))
    return route(first, batch, begin, count, generation, next);
  targets_.clear();
  std::size_t slot = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (slot >= targets_.size() || targets_[slot] != target[i]) {
      slot = static_cast<std::size_t>(std::find(targets_.begin(), targets_.end(), target[i]) - targets_.begin());
      if (slot == targets_.size()) {
        targets_.push_back(target[i]);
        if (group_lanes_.size() < targets_.size()) group_lanes_.emplace_back();
        group_lanes_[slot].clear();
      }
    }
    group_lanes_[slot].push_back(static_cast<std::uint32_t>(i));
  }
  for (std::size_t t = 0; t < targets_.size(); ++t) {
    const std::vector<std::uint32_t>& lanes = group_lanes_[t];
    FaceBatch& group = group_[batch.size()];
    group.clear();
    const std::span<const std::uint32_t> chain = chain_for(targets_[t], batch.size());
    group.gather(batch, begin, lanes.data(), lanes.size(),
                 targets_[t] == kKept ? gathered_ : moved(chain.data(), chain.size(), false));
    route(targets_[t], group, 0, lanes.size(), generation, next);
  }
}

std::span<const std::uint32_t> Dispatcher::chain_for(const std::uint32_t& target, int size) const {
  if (target == kKept) return {};
  if (target != kBySize) return {&target, 1};
  return subdivision_.rules_for_size[size];
}

void Dispatcher::route(std::uint32_t target, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
                       Level& next) {
  if (target == kKept) return carry(in, begin, count, next);
  const std::span<const std::uint32_t> chain = chain_for(target, in.size());
  offer(chain.data(), chain.size(), &in, begin, count, generation, next);
}

// Down the chain: each guard partitions the faces still on offer into those its rule takes, which
// it runs on, and the rest, which stay on offer: both in one pass, the taken ones first.
void Dispatcher::offer(const std::uint32_t* chain, std::size_t length, const FaceBatch* in, std::size_t begin,
                       std::size_t count, int generation, Level& next) {
  for (std::size_t k = 0; k < length && count > 0; ++k) {
    const RuleProgram& rule = subdivision_.rules[chain[k]];
    if (!rule.guarded()) return expand(rule, *in, begin, count, generation, next);
    if (holds_.size() < count) holds_.resize(count);
    std::uint8_t* holds = holds_.data();
    std::size_t taken = 0;
    by_slices(begin, count, [&](std::size_t at, std::size_t n) {
      taken += guards_->evaluate_guard(rule, *in, at, n, generation, holds + (at - begin));
    });
    if (taken == count) return expand(rule, *in, begin, count, generation, next);
    if (taken == 0) continue;
    split_.plan(holds, count);
    FaceBatch& parted = in == &parts_[0][in->size()] ? parts_[1][in->size()] : parts_[0][in->size()];
    parted.clear();
    parted.partition(*in, begin, split_, moved(chain + k, length - k, true));
    expand(rule, parted, 0, taken, generation, next);
    in = &parted;
    begin = taken;
    count -= taken;
  }
  if (count > 0 && unmatched_ == Unmatched::keep) carry(*in, begin, count, next);
}

// Of the planes kept up to date, those that faces offered `chain` are read for (after the first
// rule's guard, where `first_guard_run`): the rules' code and guards, what their children inherit
// of them, and, where they may be carried (no rule of the chain takes every face), all. So the
// last generation's faces, whose children take no attribute, move with their corners alone.
FaceAttributes Dispatcher::moved(const std::uint32_t* chain, std::size_t length, bool first_guard_run) const {
  FaceAttributes read{.paths = written_->paths, .materials = written_->materials, .origins = written_->origins};
  for (std::size_t k = 0; k < length; ++k) {
    const RuleProgram& rule = subdivision_.rules[chain[k]];
    const Reads& reads = reads_[rule.id];
    const bool guard_read = k > 0 || !first_guard_run;
    read.paths |= reads.code.paths || (guard_read && reads.guard.paths);
    read.indices |= reads.code.indices || (guard_read && reads.guard.indices);
    if (!rule.guarded()) return read;
  }
  return unmatched_ == Unmatched::keep ? gathered_ : read;
}

void Dispatcher::expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                        int generation, Level& next) {
  const std::vector<int>& sizes = child_sizes_[rule.id];
  // Faces made are handed on slice by slice, or kept.
  const std::size_t kept = made_ ? std::min(count, kVectorLanes) : count;
  for (int size : sizes) next[size].reserve(next[size].count() + kept * rule.children_by_size[size]);
  by_slices(begin, count, [&](std::size_t at, std::size_t n) {
    expander_.expand(rule, in, at, n, generation, *written_, next);
    if (made_)
      for (int size : sizes) hand_on(next[size]);
  });
  nodes_ += static_cast<std::uint64_t>(rule.nodes_per_application) * count;
}

// A carried face is copied into the next generation, corners and all, as the seed copies corners.
void Dispatcher::carry(const FaceBatch& in, std::size_t begin, std::size_t count, Level& next) {
  next[in.size()].append(in, begin, count);
  if (made_) hand_on(next[in.size()]);
  nodes_ += static_cast<std::uint64_t>(in.size()) * count;
}

// The faces made into `batch`, to the sink taking the generation as it is made.
void Dispatcher::hand_on(FaceBatch& batch) {
  if (batch.count() == 0) return;
  made_->consume(made_generation_, batch, 0, batch.count());
  handed_on_ += batch.count();
  batch.clear();
}

}  // namespace anygeo
