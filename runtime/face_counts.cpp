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
  // Guessing: a guard that reads the face is taken to hold, and the counts are what the rules
  // make then, neither a bound nor exact.
  Recurrence(const Subdivision& subdivision, Unmatched unmatched, bool guessing)
      : subdivision_(subdivision), unmatched_(unmatched), guessing_(guessing), columns_(subdivision.rules.size() + 2) {
    for (const RuleProgram& rule : subdivision.rules) children_.push_back(child_states(rule));
  }
  std::size_t states() const { return columns_ * (kMaxFaceSize + 1); }
  static int size_of(std::size_t state) { return static_cast<int>(state % (kMaxFaceSize + 1)); }

  std::size_t state(int size, std::uint32_t target) const {
    const std::size_t column = target == kBySize ? 0 : target == kKept ? 1 : 2 + target;
    return column * (kMaxFaceSize + 1) + static_cast<std::size_t>(size);
  }

  // Adds what `count` faces in `from`, of generation g, become in generation g+1; false where
  // they may become different things, and an upper bound, per state, was added.
  bool advance(std::size_t from, Count count, int g, std::vector<Count>& to, bool& overflow) {
    const int size = size_of(from);
    const std::size_t column = from / (kMaxFaceSize + 1);
    if (column == 1) {  // kept for good
      overflow |= add_product(to[from], count, 1);
      return true;
    }
    std::vector<std::uint32_t> outcomes;  // rules that may take the face; kKept: unmatched
    bool settled = false;
    const auto offer = [&](std::uint32_t r) {
      if (settled) return;
      const RuleProgram& rule = subdivision_.rules[r];
      if (!rule.guarded()) {
        settled = true;
      } else if (depends_on_generation_only(rule)) {
        if (!holds(rule, g)) return;
        settled = true;
      } else if (guessing_) {
        settled = true;
      }
      outcomes.push_back(r);
    };
    if (column == 0)
      for (std::uint32_t r : subdivision_.rules_for_size[size]) offer(r);
    else
      offer(static_cast<std::uint32_t>(column - 2));
    if (!settled) outcomes.push_back(kKept);
    if (outcomes.size() == 1) {
      add_outcome(outcomes[0], from, count, to, overflow);
      return true;
    }
    std::map<std::size_t, Count> bound;
    for (std::uint32_t o : outcomes) {
      std::map<std::size_t, Count> made;
      if (o == kKept) {
        if (unmatched_ == Unmatched::keep) made[from] = 1;
      } else {
        for (std::size_t s : children_[o]) ++made[s];
      }
      for (const auto& [s, n] : made) bound[s] = std::max(bound[s], n);
    }
    for (const auto& [s, n] : bound) overflow |= add_product(to[s], count, n);
    return false;
  }

 private:
  void add_outcome(std::uint32_t outcome, std::size_t from, Count count, std::vector<Count>& to, bool& overflow) {
    if (outcome == kKept) {
      if (unmatched_ == Unmatched::keep) overflow |= add_product(to[from], count, 1);
      return;
    }
    for (std::size_t s : children_[outcome]) overflow |= add_product(to[s], count, 1);
  }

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
  bool guessing_;
  std::size_t columns_;
  std::vector<std::vector<std::size_t>> children_;
  std::unique_ptr<Vm> vm_;
  std::map<std::pair<std::uint32_t, int>, bool> held_;
};

}  // namespace

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched) {
  return predict_counts(subdivision, subdivision.start, generations, unmatched);
}

static std::vector<PredictedCounts> run_recurrence(const Subdivision& subdivision, const std::vector<Face>& start,
                                                   int generations, Unmatched unmatched, bool guessing) {
  Recurrence recurrence(subdivision, unmatched, guessing);
  std::vector<PredictedCounts> out(generations + 1);
  std::vector<Count> now(recurrence.states()), next(recurrence.states());
  for (const Face& f : start) ++now[recurrence.state(static_cast<int>(f.size()), kBySize)];
  for (int g = 0; g <= generations; ++g) {
    PredictedCounts& counts = out[g];
    if (g > 0) {
      counts.overflow = out[g - 1].overflow;
      counts.exact = out[g - 1].exact;
      std::fill(next.begin(), next.end(), Count(0));
      for (std::size_t s = 0; s < now.size(); ++s)
        if (now[s]) counts.exact &= recurrence.advance(s, now[s], g - 1, next, counts.overflow);
      std::swap(now, next);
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

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, const std::vector<Face>& start,
                                            int generations, Unmatched unmatched) {
  return run_recurrence(subdivision, start, generations, unmatched, false);
}

std::vector<PredictedCounts> guess_counts(const Subdivision& subdivision, int generations, Unmatched unmatched) {
  return run_recurrence(subdivision, subdivision.start, generations, unmatched, true);
}

}  // namespace anygeo
