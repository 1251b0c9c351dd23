#include "runtime/guard_reads.hpp"

#include <algorithm>

namespace anygeo {

GuardReads guard_reads(const RuleProgram& rule) {
  std::vector<bool> computed(static_cast<std::size_t>(rule.register_count), false);
  GuardReads reads = GuardReads::generation;
  const std::uint32_t* pc = rule.guard_code.data();
  const std::uint32_t* end = pc + rule.guard_code.size();
  while (pc < end) {
    const Op op = static_cast<Op>(*pc);
    switch (op) {
      case Op::LOADK:
      case Op::MOVE:
      case Op::NEG:
      case Op::SQRT:
      case Op::ADD:
      case Op::SUB:
      case Op::MUL:
      case Op::DIV:
      case Op::ADDK:
      case Op::SUBK:
      case Op::MULK:
      case Op::DIVK:
      case Op::KSUB:
      case Op::KDIV:
      case Op::LT:
      case Op::LE:
      case Op::GT:
      case Op::GE:
      case Op::EQ:
      case Op::NE:
      case Op::LTK:
      case Op::LEK:
      case Op::GTK:
      case Op::GEK:
      case Op::EQK:
      case Op::NEK:
      case Op::AND:
      case Op::OR:
      case Op::NOT:
      case Op::GENERATION: break;
      case Op::RANDOM: reads = GuardReads::chance; break;
      default: return GuardReads::face;
    }
    // These formats are registers, constants and streams only, the destination first; a register
    // read before it is computed is a corner's.
    const std::string_view format = info(op).operands;
    for (std::size_t o = 1; o < format.size(); ++o)
      if (format[o] == 'r' && !computed[pc[1 + o]]) return GuardReads::face;
    computed[pc[1]] = true;
    pc += instruction_length(op, pc + 1);
  }
  return reads;
}

template <typename Fn>
void DrawShares::each_guard_instruction(const std::vector<std::uint32_t>& rules, Fn fn) const {
  for (std::uint32_t r : rules) {
    const std::vector<std::uint32_t>& code = subdivision_.rules[r].guard_code;
    for (const std::uint32_t* pc = code.data(); pc < code.data() + code.size();
         pc += instruction_length(static_cast<Op>(*pc), pc + 1))
      fn(static_cast<Op>(*pc), pc + 1);
  }
}

const std::vector<double>& DrawShares::operator()(const std::vector<std::uint32_t>& rules, int g) {
  bool reads_generation = false;
  each_guard_instruction(rules, [&](Op op, const std::uint32_t*) { reads_generation |= op == Op::GENERATION; });
  auto key = std::make_pair(rules, reads_generation ? g : -1);
  if (const auto found = known_.find(key); found != known_.end()) return found->second;
  return known_[std::move(key)] = measure(rules, g);
}

std::vector<double> DrawShares::measure(const std::vector<std::uint32_t>& rules, int g) {
  Draws draws;
  each_guard_instruction(rules, [&](Op op, const std::uint32_t* operands) {
    if (op == Op::RANDOM && std::find(draws.streams.begin(), draws.streams.end(), operands[1]) == draws.streams.end())
      draws.streams.push_back(operands[1]);
  });
  if (draws.streams.size() > kMostStreams) return {};
  const std::vector<std::vector<float>>& grid = grid_for(draws.streams.size());
  const std::size_t points = grid.empty() ? 1 : grid[0].size();
  for (const std::vector<float>& v : grid) draws.values.push_back(v.data());

  // The guards read no corner, so the faces' lanes are left as they are.
  const int size = subdivision_.rules[rules.front()].size;
  FaceBatch& faces = faces_[size];
  if (faces.size() != size) faces = FaceBatch(size);
  faces.clear();
  faces.reserve(points);
  faces.grow(points);
  constexpr std::size_t kUntaken = ~std::size_t{0};
  taker_.assign(points, kUntaken);
  holds_.resize(points);
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const RuleProgram& rule = subdivision_.rules[rules[k]];
    if (rule.guarded())
      for (std::size_t at = 0; at < points; at += kVectorLanes)
        vm_.evaluate_guard(rule, faces, at, std::min(kVectorLanes, points - at), g, holds_.data() + at, &draws);
    for (std::size_t i = 0; i < points; ++i)
      if (taker_[i] == kUntaken && (!rule.guarded() || holds_[i])) taker_[i] = k;
  }
  std::vector<double> shares(rules.size() + 1);
  for (std::size_t k = 0; k <= rules.size(); ++k)
    shares[k] = static_cast<double>(std::count(taker_.begin(), taker_.end(), k < rules.size() ? k : kUntaken)) /
                static_cast<double>(points);
  return shares;
}

// The points of a grid over the streams' unit cube, at the centres of its cells: values[s][i] is
// stream s's draw at point i.
const std::vector<std::vector<float>>& DrawShares::grid_for(std::size_t streams) {
  std::vector<std::vector<float>>& values = grids_[streams];
  if (streams == 0 || !values.empty()) return values;
  const auto points_for = [&](std::size_t per_axis) {
    std::size_t n = 1;
    for (std::size_t s = 0; s < streams; ++s) n *= per_axis;
    return n;
  };
  std::size_t per_axis = 2;
  while (points_for(per_axis + 1) <= kDrawPoints) ++per_axis;
  const std::size_t points = points_for(per_axis);
  values.assign(streams, std::vector<float>(points));
  for (std::size_t i = 0; i < points; ++i)
    for (std::size_t s = 0, digits = i; s < streams; ++s, digits /= per_axis)
      values[s][i] = (static_cast<float>(digits % per_axis) + 0.5f) / static_cast<float>(per_axis);
  return values;
}

}  // namespace anygeo
