#include "compiler/compiler.hpp"

#include "compiler/lowering.hpp"
#include "compiler/parser.hpp"

namespace anygeo {

std::optional<Subdivision> compile(const Source& source, const std::vector<ParamOverride>& overrides,
                                   Diagnostics& diagnostics) {
  const ast::Module module = parse(source, diagnostics);
  // Semantic checks on a tree that syntax errors cut short would mostly report their echoes.
  if (diagnostics.has_errors()) return std::nullopt;
  const CheckedModule checked = check(module, overrides, diagnostics);
  if (diagnostics.has_errors()) return std::nullopt;

  Subdivision out;
  out.source_name = source.name();
  for (std::size_t i = 0; i < module.rules.size(); ++i) {
    out.rule_for_size[module.rules[i].corners.size()] = static_cast<int>(out.rules.size());
    out.rules.push_back(lower_rule(module.rules[i], *checked.rule_scopes[i]));
    out.rules.back().id = static_cast<std::uint32_t>(i);
  }
  out.start = checked.start;
  return out;
}

}  // namespace anygeo
