#include "bench/plugins/hand_guards.hpp"

namespace anygeo::bench {

static std::uint32_t add_register(RuleProgram& rule, const std::string& name) {
  rule.register_names.push_back(name);
  return static_cast<std::uint32_t>(rule.register_count++);
}

void set_guard(Subdivision& subdivision, std::uint32_t index, GuardInput left, Op comparison, float right) {
  RuleProgram& rule = subdivision.rules[index];
  const std::uint32_t value = add_register(rule, "guard.left");
  const std::uint32_t result = add_register(rule, "guard");
  std::vector<std::uint32_t>& code = rule.guard_code;
  code.clear();
  switch (left) {
    case GuardInput::generation: code.insert(code.end(), {static_cast<std::uint32_t>(Op::GENERATION), value}); break;
    case GuardInput::index: code.insert(code.end(), {static_cast<std::uint32_t>(Op::INDEX), value}); break;
    case GuardInput::random: code.insert(code.end(), {static_cast<std::uint32_t>(Op::RANDOM), value, 0}); break;
    case GuardInput::area: {
      const std::uint32_t perimeter = add_register(rule, "guard.perimeter");
      const std::uint32_t jaggedness = add_register(rule, "guard.jaggedness");
      code.insert(code.end(), {static_cast<std::uint32_t>(Op::MEASURE), value, perimeter, jaggedness});
      break;
    }
    case GuardInput::constant: break;
  }
  rule.constants.push_back(right);
  const auto k = static_cast<std::uint32_t>(rule.constants.size() - 1);
  // As the compiler writes a comparison with a constant: one instruction.
  if (left == GuardInput::constant) code.insert(code.end(), {static_cast<std::uint32_t>(Op::LOADK), value, k});
  code.insert(code.end(), {static_cast<std::uint32_t>(compared_with_constant(comparison)), result, value, k});
  rule.guard_lines.assign(code.size(), rule.pos.line);
  rule.guard_result = result;
  if (left == GuardInput::index) subdivision.attributes.indices = true;
  if (left == GuardInput::random) subdivision.attributes.paths = true;
}

Subdivision with_generation_guards(Subdivision subdivision) {
  for (std::uint32_t r = 0; r < subdivision.rules.size(); ++r)
    set_guard(subdivision, r, GuardInput::generation, Op::GE, 0);
  return subdivision;
}

Subdivision with_random_guards(Subdivision subdivision) {
  for (std::uint32_t r = 0; r < subdivision.rules.size(); ++r)
    set_guard(subdivision, r, GuardInput::random, Op::LT, 2.0f);
  return subdivision;
}

Subdivision with_random_split(Subdivision subdivision) {
  const std::size_t rules = subdivision.rules.size();
  for (std::uint32_t r = 0; r < rules; ++r) {
    RuleProgram copy = subdivision.rules[r];
    copy.id = static_cast<std::uint32_t>(subdivision.rules.size());
    copy.name += "_other";
    subdivision.rules.push_back(std::move(copy));
    std::vector<std::uint32_t>& chain = subdivision.rules_for_size[subdivision.rules[r].size];
    if (chain == std::vector<std::uint32_t>{r}) chain = {r, subdivision.rules.back().id};
    set_guard(subdivision, r, GuardInput::random, Op::LT, 0.5f);
  }
  return subdivision;
}

Program variant(const Program& program, Subdivision (*change)(Subdivision)) {
  return make_program(change(program.subdivision()));
}

}  // namespace anygeo::bench
