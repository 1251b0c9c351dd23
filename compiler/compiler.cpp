#include "compiler/compiler.hpp"

#include "compiler/lowering.hpp"

namespace anygeo {
namespace {

bool uses(const std::vector<std::uint32_t>& code, Op wanted) {
  for (std::size_t pc = 0; pc < code.size(); pc += instruction_length(static_cast<Op>(code[pc]), &code[pc + 1]))
    if (static_cast<Op>(code[pc]) == wanted) return true;
  return false;
}

// Which attributes of a face some rule reads or writes, so that the runtime keeps only those.
FaceAttributes attributes_of(const Subdivision& s) {
  FaceAttributes a;
  for (const RuleProgram& p : s.rules) {
    for (const Child& c : p.children) {
      a.targets |= c.target != kBySize;
      a.materials |= c.material != kInheritMaterial;
    }
    for (const auto* code : {&p.code, &p.guard_code})
      a.paths |= uses(*code, Op::INDEX) || uses(*code, Op::RANDOM);
  }
  return a;
}

}  // namespace

std::optional<Subdivision> compile(const Source& source, const std::vector<ParamOverride>& overrides,
                                   Diagnostics& diagnostics, const SourceReader& read) {
  Linker linker(diagnostics, read);
  const std::optional<LinkedSubdivision> linked = linker.link(source, overrides);
  diagnostics.set_source(&source);
  if (!linked) return std::nullopt;

  Subdivision out;
  out.source_name = source.name();
  ChildNames names;
  for (std::size_t i = 0; i < linked->rules.size(); ++i)
    names.rules[linked->rules[i].rule->name.text] = static_cast<std::uint32_t>(i);
  for (const LinkedRule& r : linked->rules) {
    out.rules.push_back(lower_rule(*r.rule, *r.scope, names));
    out.rules.back().id = static_cast<std::uint32_t>(out.rules.size() - 1);
    out.rules.back().source_rule = out.rules.back().id;
    out.rules.back().source_name = r.source->name();
  }
  out.rules_for_size = linked->rules_for_size;
  out.materials = std::move(names.materials);
  out.attributes = attributes_of(out);
  out.expectations = linked->expectations;
  out.start = linked->start;
  out.params = linked->params;
  return out;
}

}  // namespace anygeo
