#include "runtime/face_counts.hpp"

#include <algorithm>
#include <map>

#include "runtime/guard_reads.hpp"
#include "runtime/vm.hpp"

namespace anygeo {
namespace {

bool add_product(Count& sum, Count a, Count b) {
  Count product;
  return __builtin_mul_overflow(a, b, &product) || __builtin_add_overflow(sum, product, &sum);
}

// The recurrence's states: a face's size and where it goes next (by size, kept, or one rule).
class Recurrence {
 public:
  Recurrence(const Subdivision& subdivision, Unmatched unmatched)
      : subdivision_(subdivision), unmatched_(unmatched), columns_(subdivision.rules.size() + 2) {
    for (const RuleProgram& rule : subdivision.rules) {
      children_.push_back(child_states(rule));
      reads_.push_back(guard_reads(rule));
    }
  }
  std::size_t states() const { return columns_ * (kMaxFaceSize + 1); }
  static int size_of(std::size_t state) { return static_cast<int>(state % (kMaxFaceSize + 1)); }

  static std::size_t state(int size, std::uint32_t target) {
    const std::size_t column = target == kBySize ? 0 : target == kKept ? 1 : 2 + target;
    return column * (kMaxFaceSize + 1) + static_cast<std::size_t>(size);
  }

  // The rules that may take a face in `from`, of generation g, in the order it is offered them,
  // and whether the last takes it for sure (else it may be left unmatched): a chain stops at its
  // first rule without a guard, or with a guard of the generation that holds, and passes over
  // those of the generation that fail.
  struct Offer {
    std::vector<std::uint32_t> rules;
    bool settled = false;
  };
  Offer offered(std::size_t from, int g) {
    const int size = size_of(from);
    const std::size_t column = from / (kMaxFaceSize + 1);
    Offer out;
    const auto offer = [&](std::uint32_t r) {
      if (out.settled) return;
      const RuleProgram& rule = subdivision_.rules[r];
      if (!rule.guarded()) {
        out.settled = true;
      } else if (reads_[r] == GuardReads::generation) {
        if (!holds(rule, g)) return;
        out.settled = true;
      }
      out.rules.push_back(r);
    };
    if (column == 0)
      for (std::uint32_t r : subdivision_.rules_for_size[size]) offer(r);
    else
      offer(static_cast<std::uint32_t>(column - 2));
    return out;
  }

  // What a face in `from`, of generation g, may become in generation g+1: the states of the
  // children of each rule that may take it (or the face itself, carried), as offered(). One
  // outcome where its rule is known before the run; none where it is dropped unmatched.
  std::vector<std::vector<std::size_t>> outcomes(std::size_t from, int g) {
    if (from / (kMaxFaceSize + 1) == 1) return {{from}};  // kept for good
    const Offer offer = offered(from, g);
    std::vector<std::vector<std::size_t>> out;
    for (std::uint32_t r : offer.rules) out.push_back(children_[r]);
    if (!offer.settled)
      out.push_back(unmatched_ == Unmatched::keep ? std::vector<std::size_t>{from} : std::vector<std::size_t>{});
    return out;
  }

  // The share of faces in `from`, of generation g, that comes to each of outcomes(from, g);
  // empty where a guard they are offered reads the face itself.
  std::vector<double> outcome_shares(std::size_t from, int g) {
    if (from / (kMaxFaceSize + 1) == 1) return {1.0};
    const Offer offer = offered(from, g);
    if (offer.rules.size() == 1 && offer.settled) return {1.0};
    if (offer.rules.empty()) return {1.0};  // unmatched for sure
    for (std::uint32_t r : offer.rules)
      if (reads_[r] == GuardReads::face) return {};
    if (!draw_shares_) draw_shares_ = std::make_unique<DrawShares>(subdivision_);
    std::vector<double> shares = (*draw_shares_)(offer.rules, g);
    if (offer.settled && !shares.empty()) shares.pop_back();  // none is left: the last rule takes the rest
    return shares;
  }

  // The mean over seeds of generation g+1's faces by state, added to `next` from generation g's
  // in `now`; false where a guard that decides reads the face itself.
  bool expect(const std::vector<double>& now, int g, std::vector<double>& next) {
    for (std::size_t s = 0; s < now.size(); ++s) {
      if (now[s] == 0) continue;
      const std::vector<double> shares = outcome_shares(s, g);
      if (shares.empty()) return false;
      const std::vector<std::vector<std::size_t>> possible = outcomes(s, g);
      for (std::size_t k = 0; k < possible.size(); ++k)
        for (std::size_t c : possible[k]) next[c] += now[s] * shares[k];
    }
    return true;
  }

  // Adds what `count` faces in `from`, of generation g, become in generation g+1; false where
  // they may become different things, and the most of each state that any of them makes was
  // added (which keeps every state that may occur, for bound_at()). Sets `carried` where one of
  // them may be the face itself.
  bool advance(std::size_t from, Count count, int g, std::vector<Count>& to, bool& overflow, bool& carried) {
    const std::vector<std::vector<std::size_t>> possible = outcomes(from, g);
    for (const std::vector<std::size_t>& children : possible) carried |= children == std::vector<std::size_t>{from};
    if (possible.size() == 1) {
      for (std::size_t s : possible[0]) overflow |= add_product(to[s], count, 1);
      return true;
    }
    std::map<std::size_t, Count> most;
    for (const std::vector<std::size_t>& children : possible) {
      std::map<std::size_t, Count> made;
      for (std::size_t s : children) ++made[s];
      for (const auto& [s, n] : made) most[s] = std::max(most[s], n);
    }
    for (const auto& [s, n] : most) overflow |= add_product(to[s], count, n);
    return false;
  }

  // At most how many faces of generation `last` a face of generation g has below it, for each g
  // from `last` down to 0 and each state that may occur (`reach`, by generation; every state where
  // it is null), in k = sizes.size() + 2 quantities: one per size in `sizes` (faces of that size),
  // then all faces, then their corners. Backwards from `last`, each state's bound is, quantity by
  // quantity, the largest of its outcomes' sums. This is tighter than the forward recurrence, which takes
  // the most of each child state separately and so adds up outcomes that exclude each other: a
  // cell that either opens into four kept frames or splits into four cells counted eight faces
  // there, where this counts four. As each quantity is the most of its own, the sizes' may add up
  // to more than the faces', no face taking every outcome at once. Calls layer(g, bounds) with
  // bounds[state * k + quantity]; false where a count overflowed.
  template <typename Layer>
  bool walk_back(int last, const std::vector<int>& sizes, const std::vector<std::vector<bool>>* reach, Layer layer) {
    const std::size_t k = sizes.size() + 2;
    const auto occurs = [&](int g, std::size_t s) { return !reach || (*reach)[static_cast<std::size_t>(g)][s]; };
    // Reused: a run's scheduler asks for 16 generations.
    set_leaves(
        sizes, [&](std::size_t s) { return occurs(last, s); }, below_);
    above_.assign(states() * k, 0);
    layer(last, below_);
    bool overflow = false;
    for (int g = last - 1; g >= 0; --g) {
      for (std::size_t s = 0; s < states(); ++s)
        if (occurs(g, s)) overflow |= !most_of(outcomes(s, g), below_, k, &above_[s * k]);
      std::swap(below_, above_);
      layer(g, below_);
    }
    return !overflow;
  }

  // At most how many faces (by size, in all, and their corners) generation `last` has, from the
  // faces `start` of generation 0, over the sizes and states that may occur.
  PredictedCounts bound_at(int last, const std::vector<Count>& start, const std::vector<std::vector<bool>>& reach) {
    std::vector<int> sizes;
    for (const std::vector<bool>& states_of_generation : reach)
      for (std::size_t s = 0; s < states(); ++s)
        if (states_of_generation[s] && std::find(sizes.begin(), sizes.end(), size_of(s)) == sizes.end())
          sizes.push_back(size_of(s));
    PredictedCounts out;
    out.overflow = !walk_back(last, sizes, &reach, [&](int g, const std::vector<Count>& below) {
      if (g == 0) add_from(start, sizes, below, out);
    });
    return out;
  }

  // Every size a face may have, from faces `start` (the start's, and those of any rule's children).
  std::vector<int> sizes_from(const std::vector<Count>& start) const {
    std::vector<int> sizes;
    const auto add = [&](int size) {
      if (std::find(sizes.begin(), sizes.end(), size) == sizes.end()) sizes.push_back(size);
    };
    for (std::size_t s = 0; s < states(); ++s)
      if (start[s]) add(size_of(s));
    for (const std::vector<std::size_t>& children : children_)
      for (std::size_t c : children) add(size_of(c));
    return sizes;
  }

  // Whether every state's outcomes are the same in every generation: no guard decides by the
  // generation alone. A face's bound then depends only on how many generations lie below it.
  bool same_every_generation() const {
    return std::none_of(reads_.begin(), reads_.end(), [](GuardReads r) { return r == GuardReads::generation; });
  }

  // bound_at(last, ...) where same_every_generation(), over `sizes` (each that may occur): the
  // bounds of subtrees one generation deeper are made from those of the last depth asked for, so
  // asking for generations 0, 1, 2, ... is one pass down, where walk_back() makes one for each.
  PredictedCounts bound_by_depth(int last, const std::vector<Count>& start, const std::vector<int>& sizes) {
    const std::size_t k = sizes.size() + 2;
    if (depth_ < 0 || last < depth_) {
      // The states a face from the start may ever be in, and what each may become.
      fixed_outcomes_.assign(states(), {});
      std::vector<bool> live(states(), false);
      live_.clear();
      for (std::size_t s = 0; s < states(); ++s)
        if (start[s]) live_.push_back(s), live[s] = true;
      for (std::size_t i = 0; i < live_.size(); ++i) {
        fixed_outcomes_[live_[i]] = outcomes(live_[i], 0);
        for (const std::vector<std::size_t>& children : fixed_outcomes_[live_[i]])
          for (std::size_t c : children)
            if (!live[c]) live_.push_back(c), live[c] = true;
      }
      set_leaves(
          sizes, [&](std::size_t s) { return live[s]; }, depth_below_);
      depth_above_.assign(states() * k, 0);
      depth_ = 0;
      depth_overflow_ = false;
    }
    for (; depth_ < last; ++depth_) {
      for (std::size_t s : live_)
        depth_overflow_ |= !most_of(fixed_outcomes_[s], depth_below_, k, &depth_above_[s * k]);
      std::swap(depth_below_, depth_above_);
    }
    PredictedCounts out;
    add_from(start, sizes, depth_below_, out);
    out.overflow |= depth_overflow_;
    return out;
  }

  // By generation g and state, at most how many faces of generation `last` a face in that state
  // at g has below it; none where that overflows.
  std::vector<std::vector<double>> subtree_bounds(int last) {
    std::vector<std::vector<double>> out(static_cast<std::size_t>(last) + 1, std::vector<double>(states()));
    const bool counted = walk_back(last, {}, nullptr, [&](int g, const std::vector<Count>& below) {
      for (std::size_t s = 0; s < states(); ++s)
        out[static_cast<std::size_t>(g)][s] = static_cast<double>(below[s * 2]);
    });
    if (!counted) out.clear();
    return out;
  }

 private:
  // The state of each child a rule makes, in EMIT order.
  std::vector<std::size_t> child_states(const RuleProgram& rule) const {
    std::vector<std::size_t> out;
    const std::uint32_t* pc = rule.code.data();
    const std::uint32_t* end = pc + rule.code.size();
    while (pc < end) {
      const Op op = static_cast<Op>(*pc);
      if (op == Op::EMIT) {
        const std::size_t k = out.size();
        const bool labelled = subdivision_.attributes.targets && k < rule.children.size();
        out.push_back(state(static_cast<int>(pc[1]), labelled ? rule.children[k].target : kBySize));
      }
      pc += instruction_length(op, pc + 1);
    }
    return out;
  }

  // The bounds of subtrees no generation deep, in walk_back()'s layout: a face of its own size,
  // for each state where `occurs`, else none.
  template <typename Occurs>
  void set_leaves(const std::vector<int>& sizes, Occurs occurs, std::vector<Count>& bounds) const {
    const std::size_t faces = sizes.size(), corners = faces + 1, k = faces + 2;
    bounds.assign(states() * k, 0);
    for (std::size_t s = 0; s < states(); ++s) {
      if (!occurs(s)) continue;
      const auto slot = static_cast<std::size_t>(std::find(sizes.begin(), sizes.end(), size_of(s)) - sizes.begin());
      if (slot < faces) bounds[s * k + slot] = 1;
      bounds[s * k + faces] = 1;
      bounds[s * k + corners] = static_cast<Count>(size_of(s));
    }
  }

  // Into most[0..k): quantity by quantity, the largest over `possible` outcomes of the sum of
  // their children's bounds in `below`; false where a sum overflowed.
  bool most_of(const std::vector<std::vector<std::size_t>>& possible, const std::vector<Count>& below, std::size_t k,
               Count* most) {
    sum_.resize(k);
    bool overflow = false;
    std::fill(most, most + k, Count(0));
    for (const std::vector<std::size_t>& children : possible) {
      std::fill(sum_.begin(), sum_.end(), Count(0));
      for (std::size_t c : children)
        for (std::size_t i = 0; i < k; ++i) overflow |= add_product(sum_[i], below[c * k + i], 1);
      for (std::size_t i = 0; i < k; ++i) most[i] = std::max(most[i], sum_[i]);
    }
    return !overflow;
  }

  // Adds the bounds of the faces `start` to `out`, from their states' in `below`.
  void add_from(const std::vector<Count>& start, const std::vector<int>& sizes, const std::vector<Count>& below,
                PredictedCounts& out) const {
    const std::size_t faces = sizes.size(), corners = faces + 1, k = faces + 2;
    out.exact = false;
    for (std::size_t s = 0; s < states(); ++s) {
      if (!start[s]) continue;
      for (std::size_t i = 0; i < faces; ++i)
        out.overflow |= add_product(out.by_size[sizes[i]], start[s], below[s * k + i]);
      out.overflow |= add_product(out.faces, start[s], below[s * k + faces]);
      out.overflow |= add_product(out.corners, start[s], below[s * k + corners]);
    }
  }

  // A guard of the generation alone, run on one face (any face: it reads none).
  bool holds(const RuleProgram& rule, int g) {
    const auto key = std::make_pair(rule.id, g);
    if (const auto found = held_.find(key); found != held_.end()) return found->second;
    if (!vm_) vm_ = std::make_unique<Vm>(subdivision_);
    FaceBatch face(rule.size);
    face.append(LooseFace{Face(static_cast<std::size_t>(rule.size))});
    std::uint8_t taken = 0;
    vm_->evaluate_guard(rule, face, 0, 1, g, &taken);
    return held_[key] = taken != 0;
  }

  const Subdivision& subdivision_;
  Unmatched unmatched_;
  std::size_t columns_;
  std::vector<std::vector<std::size_t>> children_;
  std::vector<GuardReads> reads_;  // by rule
  std::unique_ptr<Vm> vm_;
  std::unique_ptr<DrawShares> draw_shares_;
  std::map<std::pair<std::uint32_t, int>, bool> held_;
  std::vector<Count> below_, above_, sum_;  // walk_back()'s, reused
  // bound_by_depth()'s: each live state's outcomes, and the bounds of subtrees depth_ deep.
  std::vector<std::vector<std::vector<std::size_t>>> fixed_outcomes_;
  std::vector<std::size_t> live_;  // the states a start face may come to, in the order found
  std::vector<Count> depth_below_, depth_above_;
  int depth_ = -1;
  bool depth_overflow_ = false;
};

ExpectedCounts expected_from(const std::vector<double>& by_state) {
  ExpectedCounts out;
  for (std::size_t s = 0; s < by_state.size(); ++s) out.by_size[Recurrence::size_of(s)] += by_state[s];
  for (int size = 0; size <= kMaxFaceSize; ++size) {
    out.faces += out.by_size[size];
    out.corners += out.by_size[size] * size;
  }
  return out;
}

}  // namespace

std::vector<std::vector<double>> subtree_bounds(const Subdivision& subdivision, int last, Unmatched unmatched) {
  return Recurrence(subdivision, unmatched).subtree_bounds(last);
}

std::size_t count_state(const Subdivision& subdivision, int size, std::uint32_t target) {
  return Recurrence::state(size, subdivision.attributes.targets ? target : kBySize);
}

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched,
                                            bool means) {
  return predict_counts(subdivision, subdivision.start, generations, unmatched, means);
}

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, const std::vector<Face>& start,
                                            int generations, Unmatched unmatched, bool means) {
  Recurrence recurrence(subdivision, unmatched);
  std::vector<PredictedCounts> out(generations + 1);
  std::vector<Count> now(recurrence.states()), next(recurrence.states());
  for (const Face& f : start) ++now[Recurrence::state(static_cast<int>(f.size()), kBySize)];
  const std::vector<Count> first = now;
  std::vector<std::vector<bool>> reach;  // by generation, the states that may occur
  const bool by_depth = recurrence.same_every_generation();
  const std::vector<int> sizes = recurrence.sizes_from(first);
  // The mean counts by state, while no guard that decides reads the face.
  std::vector<double> mean(now.begin(), now.end()), mean_next(now.size());
  bool by_chance = means;
  for (int g = 0; g <= generations; ++g) {
    PredictedCounts& counts = out[g];
    if (g > 0) {
      counts.overflow = out[g - 1].overflow;
      counts.exact = out[g - 1].exact;
      counts.carried = out[g - 1].carried;
      std::fill(next.begin(), next.end(), Count(0));
      for (std::size_t s = 0; s < now.size(); ++s)
        if (now[s]) counts.exact &= recurrence.advance(s, now[s], g - 1, next, counts.overflow, counts.carried);
      std::swap(now, next);
      if (by_chance && !counts.exact) {
        std::fill(mean_next.begin(), mean_next.end(), 0.0);
        by_chance = recurrence.expect(mean, g - 1, mean_next);
        std::swap(mean, mean_next);
      } else if (by_chance) {
        std::copy(now.begin(), now.end(), mean.begin());
      }
    }
    reach.emplace_back(now.size());
    for (std::size_t s = 0; s < now.size(); ++s) reach.back()[s] = now[s] != 0;
    if (!counts.exact) {
      const bool overflow = counts.overflow, carried = counts.carried;
      counts = by_depth ? recurrence.bound_by_depth(g, first, sizes) : recurrence.bound_at(g, first, reach);
      counts.overflow |= overflow;
      counts.carried = carried;
    } else {
      for (std::size_t s = 0; s < now.size(); ++s)
        if (now[s]) counts.overflow |= add_product(counts.by_size[Recurrence::size_of(s)], now[s], 1);
      for (int s = 0; s <= kMaxFaceSize; ++s) {
        counts.overflow |= add_product(counts.faces, counts.by_size[s], 1);
        counts.overflow |= add_product(counts.corners, counts.by_size[s], static_cast<Count>(s));
      }
    }
    if (by_chance) counts.expected = expected_from(mean);
  }
  return out;
}

}  // namespace anygeo
