#include "compiler/compiler.hpp"

#include <fmt/format.h>

#include "compiler/reachability.hpp"
#include "compiler/specialisation.hpp"

namespace anygeo {
namespace {

// Which attributes of a face some rule reads or writes, so that the runtime keeps only those.
FaceAttributes attributes_of(const Subdivision& s) {
  FaceAttributes a;
  for (const RuleProgram& p : s.rules) {
    for (const Child& c : p.children) {
      a.targets |= c.target != kBySize;
      a.materials |= c.material != kInheritMaterial;
    }
    for (const auto* code : {&p.code, &p.guard_code}) {
      const FaceAttributes read = attributes_read(*code);
      a.indices |= read.indices;
      a.paths |= read.paths;
    }
  }
  return a;
}

// A parameter of the file that nothing reads (a rule, a guard, an import's argument, another
// parameter, the start shape): once every rule, those for any polygon at each of their sizes too,
// has been checked. Only the file's own: an imported file's parameters are its author's.
void warn_of_unread_params(const LinkedSubdivision& linked, Diagnostics& diagnostics) {
  for (const Parameter& p : linked.params)
    if (const Symbol* s = linked.globals->find(p.name); s && !s->used)
      diagnostics.warning(p.pos, fmt::format("parameter '{}' is never read", p.name));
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
  out.start = linked->start;
  lower_rules(*linked, out, diagnostics);
  if (diagnostics.has_errors()) return std::nullopt;
  warn_of_rules_the_start_cannot_reach(*linked, out, diagnostics);
  warn_of_unread_params(*linked, diagnostics);
  out.attributes = attributes_of(out);
  out.params = linked->params;
  return out;
}

}  // namespace anygeo
