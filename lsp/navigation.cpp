// Go to definition and find references, across the files that import one another.
#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {

Json definition(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const SymbolRecord* s = symbol_at(symbols_of(workspace, cursor), cursor);
  if (!s) return nullptr;
  return location_json(workspace, s->definition);
}

Json references(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const SymbolRecord* s = symbol_at(symbols_of(workspace, cursor), cursor);
  if (!s) return nullptr;
  const bool with_definition = params.value("/context/includeDeclaration"_json_pointer, true);
  Json out = Json::array();
  for (const SymbolPlace& p : places_naming(workspace, *s))
    if (with_definition || !same_place(p, s->definition)) out.push_back(location_json(workspace, p));
  return out;
}

}  // namespace anygeo::lsp
