// The outline: the file's parameters, and its rules with their corners, nodes and lets.
#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {
namespace {

// The protocol's SymbolKind.
int outline_kind(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::param: return 14;  // Constant
    case SymbolKind::rule: return 5;    // Class
    case SymbolKind::corner: return 8;  // Field
    case SymbolKind::node:
    case SymbolKind::let:
    case SymbolKind::loop: return 13;  // Variable
  }
  return 13;
}

Json outline_entry(Workspace& workspace, const SymbolRecord& s) {
  const Json range = range_json(workspace, s.definition);
  return {{"name", s.name}, {"detail", s.detail},      {"kind", outline_kind(s.kind)},
          {"range", range}, {"selectionRange", range}, {"children", Json::array()}};
}

}  // namespace

Json document_symbols(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const std::vector<SymbolRecord>& symbols = symbols_of(workspace, cursor);
  Json out = Json::array();
  for (const SymbolRecord& s : symbols) {
    if (!same_file(s.definition.file, cursor.path)) continue;
    if (s.kind == SymbolKind::param) out.push_back(outline_entry(workspace, s));
    if (s.kind != SymbolKind::rule) continue;
    Json rule = outline_entry(workspace, s);
    SymbolPlace end = s.definition;
    for (const SymbolRecord& child : symbols)
      if (child.kind != SymbolKind::param && child.kind != SymbolKind::rule &&
          same_file(child.definition.file, cursor.path) &&
          rule_around(symbols, cursor.path, child.definition.line, child.definition.column) == &s) {
        rule["children"].push_back(outline_entry(workspace, child));
        end = child.definition;
      }
    // The rule's range runs from its name to its last name's end, so that it holds its children.
    rule["range"]["end"] = range_json(workspace, end)["end"];
    out.push_back(std::move(rule));
  }
  return out;
}

}  // namespace anygeo::lsp
