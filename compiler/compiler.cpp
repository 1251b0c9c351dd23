#include "compiler/compiler.hpp"

#include "compiler/lowering.hpp"

namespace anygeo {

std::optional<Subdivision> compile(const Source& source, const std::vector<ParamOverride>& overrides,
                                   Diagnostics& diagnostics, const SourceReader& read) {
  Linker linker(diagnostics, read);
  const std::optional<LinkedSubdivision> linked = linker.link(source, overrides);
  diagnostics.set_source(&source);
  if (!linked) return std::nullopt;

  Subdivision out;
  out.source_name = source.name();
  for (const LinkedRule& r : linked->rules) {
    out.rules_for_size[r.rule->corners.size()].push_back(static_cast<std::uint32_t>(out.rules.size()));
    out.rules.push_back(lower_rule(*r.rule, *r.scope));
    out.rules.back().id = static_cast<std::uint32_t>(out.rules.size() - 1);
    out.rules.back().source_name = r.source->name();
  }
  out.expectations = linked->expectations;
  out.start = linked->start;
  out.params = linked->params;
  return out;
}

}  // namespace anygeo
