#include "compiler/compiler.hpp"

#include "compiler/lowering.hpp"
#include "compiler/specialisation.hpp"

namespace anygeo {

std::optional<Subdivision> compile(const Source& source, const std::vector<ParamOverride>& overrides,
                                   Diagnostics& diagnostics, const SourceReader& read) {
  Linker linker(diagnostics, read);
  const std::optional<LinkedSubdivision> linked = linker.link(source, overrides);
  diagnostics.set_source(&source);
  if (!linked) return std::nullopt;

  Subdivision out;
  out.source_name = source.name();
  std::vector<int> program_of(linked->rules.size(), -1);  // a fixed-size rule's index in out.rules
  for (std::size_t i = 0; i < linked->rules.size(); ++i) {
    const LinkedRule& r = linked->rules[i];
    if (r.rule->any_polygon) continue;
    program_of[i] = static_cast<int>(out.rules.size());
    out.rules_for_size[r.rule->corners.size()].push_back(static_cast<std::uint32_t>(out.rules.size()));
    out.rules.push_back(lower_rule(*r.rule, *r.scope));
    out.rules.back().id = static_cast<std::uint32_t>(out.rules.size() - 1);
    out.rules.back().source_name = r.source->name();
    out.rules.back().source_rule = static_cast<std::uint32_t>(i);
  }
  out.start = linked->start;
  specialise_any_polygon_rules(*linked, out, diagnostics);
  if (diagnostics.has_errors()) return std::nullopt;
  // Expectations of rules are of fixed-size ones (the linker refuses those of `<P...>` rules).
  out.expectations = linked->expectations;
  for (Expectation& e : out.expectations)
    if (e.rule >= 0) e.rule = program_of[static_cast<std::size_t>(e.rule)];
  out.params = linked->params;
  return out;
}

}  // namespace anygeo
