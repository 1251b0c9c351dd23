#include "runtime/face_counts.hpp"

#include <algorithm>
#include <map>

#include "runtime/vm.hpp"

namespace anygeo {
namespace {

bool add_product(Count& sum, Count a, Count b) {
  Count product;
  return __builtin_mul_overflow(a, b, &product) || __builtin_add_overflow(sum, product, &sum);
}

// What a guard depends on, read from its code: nothing but the generation and constants (then
// every face of a generation takes the same branch, and counts stay exact), or the face itself.
bool depends_on_generation_only(const RuleProgram& rule) {
  std::vector<bool> computed(static_cast<std::size_t>(rule.register_count), false);
  const std::uint32_t* pc = rule.guard_code.data();
  const std::uint32_t* end = pc + rule.guard_code.size();
  while (pc < end) {
    const Op op = static_cast<Op>(*pc);
    switch (op) {
      case Op::LOADK: case Op::MOVE: case Op::NEG: case Op::SQRT: case Op::ADD: case Op::SUB: case Op::MUL:
      case Op::DIV: case Op::ADDK: case Op::SUBK: case Op::MULK: case Op::DIVK: case Op::KSUB: case Op::KDIV:
      case Op::LT: case Op::LE: case Op::GT: case Op::GE: case Op::EQ: case Op::NE: case Op::AND: case Op::OR:
      case Op::NOT: case Op::GENERATION: break;
      default: return false;
    }
    // These formats are registers and constants only, the destination first.
    const std::string_view format = info(op).operands;
    for (std::size_t o = 1; o < format.size(); ++o)
      if (format[o] == 'r' && !computed[pc[1 + o]]) return false;
    computed[pc[1]] = true;
    pc += instruction_length(op, pc + 1);
  }
  return true;
}

// The recurrence's states: a face's size and where it goes next (by size, kept, or one rule).
class Recurrence {
 public:
  Recurrence(const Subdivision& subdivision, Unmatched unmatched)
      : subdivision_(subdivision), unmatched_(unmatched), columns_(subdivision.rules.size() + 2) {
    for (const RuleProgram& rule : subdivision.rules) children_.push_back(child_states(rule));
  }
  std::size_t states() const { return columns_ * (kMaxFaceSize + 1); }
  static int size_of(std::size_t state) { return static_cast<int>(state % (kMaxFaceSize + 1)); }

  static std::size_t state(int size, std::uint32_t target) {
    const std::size_t column = target == kBySize ? 0 : target == kKept ? 1 : 2 + target;
    return column * (kMaxFaceSize + 1) + static_cast<std::size_t>(size);
  }

  // What a face in `from`, of generation g, may become in generation g+1: the states of the
  // children of each rule that may take it (or the face itself, carried). One outcome where its
  // rule is known before the run; none where it is dropped unmatched.
  std::vector<std::vector<std::size_t>> outcomes(std::size_t from, int g) {
    const int size = size_of(from);
    const std::size_t column = from / (kMaxFaceSize + 1);
    if (column == 1) return {{from}};  // kept for good
    std::vector<std::vector<std::size_t>> out;
    bool settled = false;
    const auto offer = [&](std::uint32_t r) {
      if (settled) return;
      const RuleProgram& rule = subdivision_.rules[r];
      if (!rule.guarded()) {
        settled = true;
      } else if (depends_on_generation_only(rule)) {
        if (!holds(rule, g)) return;
        settled = true;
      }
      out.push_back(children_[r]);
    };
    if (column == 0)
      for (std::uint32_t r : subdivision_.rules_for_size[size]) offer(r);
    else
      offer(static_cast<std::uint32_t>(column - 2));
    if (!settled) out.push_back(unmatched_ == Unmatched::keep ? std::vector<std::size_t>{from} : std::vector<std::size_t>{});
    return out;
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
    const std::size_t faces = sizes.size(), corners = faces + 1, k = faces + 2;
    const auto occurs = [&](int g, std::size_t s) { return !reach || (*reach)[static_cast<std::size_t>(g)][s]; };
    // Reused: a run's scheduler asks for 16 generations.
    below_.assign(states() * k, 0);
    above_.assign(states() * k, 0);
    sum_.resize(k);
    most_.resize(k);
    bool overflow = false;
    for (std::size_t s = 0; s < states(); ++s) {
      if (!occurs(last, s)) continue;
      const auto slot = std::find(sizes.begin(), sizes.end(), size_of(s)) - sizes.begin();
      if (static_cast<std::size_t>(slot) < faces) below_[s * k + static_cast<std::size_t>(slot)] = 1;
      below_[s * k + faces] = 1;
      below_[s * k + corners] = static_cast<Count>(size_of(s));
    }
    layer(last, below_);
    for (int g = last - 1; g >= 0; --g) {
      for (std::size_t s = 0; s < states(); ++s) {
        if (!occurs(g, s)) continue;
        std::fill(most_.begin(), most_.end(), Count(0));
        for (const std::vector<std::size_t>& children : outcomes(s, g)) {
          std::fill(sum_.begin(), sum_.end(), Count(0));
          for (std::size_t c : children)
            for (std::size_t i = 0; i < k; ++i) overflow |= add_product(sum_[i], below_[c * k + i], 1);
          for (std::size_t i = 0; i < k; ++i) most_[i] = std::max(most_[i], sum_[i]);
        }
        std::copy(most_.begin(), most_.end(), above_.begin() + static_cast<std::ptrdiff_t>(s * k));
      }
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
    const std::size_t faces = sizes.size(), corners = faces + 1, k = faces + 2;
    PredictedCounts out;
    out.exact = false;
    out.overflow = !walk_back(last, sizes, &reach, [&](int g, const std::vector<Count>& below) {
      if (g > 0) return;
      for (std::size_t s = 0; s < states(); ++s) {
        if (!start[s]) continue;
        for (std::size_t i = 0; i < faces; ++i) out.overflow |= add_product(out.by_size[sizes[i]], start[s], below[s * k + i]);
        out.overflow |= add_product(out.faces, start[s], below[s * k + faces]);
        out.overflow |= add_product(out.corners, start[s], below[s * k + corners]);
      }
    });
    return out;
  }

  // By generation g and state, at most how many faces of generation `last` a face in that state
  // at g has below it; none where that overflows.
  std::vector<std::vector<double>> subtree_bounds(int last) {
    std::vector<std::vector<double>> out(static_cast<std::size_t>(last) + 1, std::vector<double>(states()));
    const bool counted = walk_back(last, {}, nullptr, [&](int g, const std::vector<Count>& below) {
      for (std::size_t s = 0; s < states(); ++s) out[static_cast<std::size_t>(g)][s] = static_cast<double>(below[s * 2]);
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
  std::unique_ptr<Vm> vm_;
  std::map<std::pair<std::uint32_t, int>, bool> held_;
  std::vector<Count> below_, above_, sum_, most_;  // walk_back()'s, reused
};

}  // namespace

std::vector<std::vector<double>> subtree_bounds(const Subdivision& subdivision, int last, Unmatched unmatched) {
  return Recurrence(subdivision, unmatched).subtree_bounds(last);
}

std::size_t count_state(const Subdivision& subdivision, int size, std::uint32_t target) {
  return Recurrence::state(size, subdivision.attributes.targets ? target : kBySize);
}

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched) {
  return predict_counts(subdivision, subdivision.start, generations, unmatched);
}

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, const std::vector<Face>& start,
                                            int generations, Unmatched unmatched) {
  Recurrence recurrence(subdivision, unmatched);
  std::vector<PredictedCounts> out(generations + 1);
  std::vector<Count> now(recurrence.states()), next(recurrence.states());
  for (const Face& f : start) ++now[recurrence.state(static_cast<int>(f.size()), kBySize)];
  const std::vector<Count> first = now;
  std::vector<std::vector<bool>> reach;  // by generation, the states that may occur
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
    }
    reach.emplace_back(now.size());
    for (std::size_t s = 0; s < now.size(); ++s) reach.back()[s] = now[s] != 0;
    if (!counts.exact) {
      const bool overflow = counts.overflow, carried = counts.carried;
      counts = recurrence.bound_at(g, first, reach);
      counts.overflow |= overflow;
      counts.carried = carried;
      continue;
    }
    for (std::size_t s = 0; s < now.size(); ++s)
      if (now[s]) counts.overflow |= add_product(counts.by_size[Recurrence::size_of(s)], now[s], 1);
    for (int s = 0; s <= kMaxFaceSize; ++s) {
      counts.overflow |= add_product(counts.faces, counts.by_size[s], 1);
      counts.overflow |= add_product(counts.corners, counts.by_size[s], static_cast<Count>(s));
    }
  }
  return out;
}

}  // namespace anygeo
