#include "compiler/disassembler.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace anygeo {

static std::string node_name(const RuleProgram& p, std::uint32_t reg) {
  const std::string& x = p.register_names[reg];
  return x.substr(0, x.size() - 2);
}

// One line per instruction: its number, source line, opcode, raw operands, and what they name.
static std::string instructions(const RuleProgram& p, const std::vector<std::uint32_t>& code,
                                const std::vector<std::size_t>& lines) {
  std::string out;
  std::size_t index = 0;
  for (std::size_t pc = 0; pc < code.size(); ++index) {
    const Op op = static_cast<Op>(code[pc]);
    const std::uint32_t* operands = &code[pc + 1];
    std::string raw, names;
    std::size_t i = 0;
    auto add = [&](const std::string& r, const std::string& n) {
      raw += (raw.empty() ? "" : " ") + r;
      names += (names.empty() ? "" : " ") + n;
    };
    for (char f : info(op).operands) {
      if (f == '*') {
        const std::uint32_t count = operands[i++];
        add(fmt::format("#{}", count), fmt::format("#{}", count));
        for (std::uint32_t j = 0; j < count; ++j, ++i) add(fmt::format("n{}", operands[i]), node_name(p, operands[i]));
        break;
      }
      const std::uint32_t v = operands[i++];
      if (f == 'r') add(fmt::format("r{}", v), p.register_names[v]);
      if (f == 'n') add(fmt::format("n{}", v), node_name(p, v));
      if (f == 'k') add(fmt::format("k{}", v), fmt::format("{}", p.constants[v]));
      if (f == 'i') add(fmt::format("{}", v), fmt::format("{}", v));
    }
    out += fmt::format("  {:>4}  [{}]  {:<14} {:<24} ; {}\n", index + 1, lines[index], info(op).name, raw, names);
    pc += instruction_length(op, operands);
  }
  return out;
}

// The children that go somewhere else than their size's rules, or name a material.
static std::string labels(const RuleProgram& p, const Subdivision& s) {
  std::vector<std::string> out;
  for (const Child& c : p.children) {
    if (c.target == kBySize && c.material == kInheritMaterial) continue;
    std::string label = fmt::format("face {}", c.index + 1);
    if (c.target == kKept) label += " -> keep";
    if (c.target != kKept && c.target != kBySize) label += " -> " + s.rules[c.target].name;
    if (c.material != kInheritMaterial) label += fmt::format(" material \"{}\"", s.materials[c.material]);
    out.push_back(std::move(label));
  }
  return out.empty() ? std::string() : fmt::format("  labelled: {}\n", fmt::join(out, ", "));
}

std::string disassemble(const RuleProgram& p, const Subdivision& s) {
  std::vector<std::string> sizes;
  for (int size = 0; size <= kMaxFaceSize; ++size)
    if (p.children_by_size[size]) sizes.push_back(fmt::format("{} of size {}", p.children_by_size[size], size));
  const std::string children = fmt::format("{}", fmt::join(sizes, ", "));
  // A specialisation's corners are registers `P[0].x` ...: the name before '[' is the one `<P...>` binds.
  const std::string from = p.any_polygon
                               ? fmt::format(", from <{}...>", node_name(p, 0).substr(0, node_name(p, 0).find('[')))
                               : std::string();
  std::string out = fmt::format(
      "{}rule {} ({} corners{}) at {}:{}: {} instructions, {} registers, {} constants\n"
      "  children: {}; nodes per application: {}\n",
      p.is_default ? "default " : "", p.name, p.size, from, p.source_name, p.pos.line, p.instruction_lines.size(),
      p.register_count, p.constants.size(), children.empty() ? "none" : children, p.nodes_per_application);
  out += labels(p, s);
  if (p.guarded())
    out += fmt::format("  when: {} instructions, the rule takes a face where r{} ({}) is 1\n", p.guard_lines.size(),
                       p.guard_result, p.register_names[p.guard_result]) +
           instructions(p, p.guard_code, p.guard_lines) + "  then:\n";
  return out + instructions(p, p.code, p.instruction_lines);
}

std::string disassemble(const Subdivision& s) {
  std::string out;
  for (const RuleProgram& p : s.rules) out += disassemble(p, s) + "\n";
  return out;
}

}  // namespace anygeo
