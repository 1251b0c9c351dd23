// Rename of a parameter, rule, corner, node or let: every place that names it, in the file and
// in the files that import it, refused where the new name is no name or would mean another thing.
#include <regex>

#include <fmt/format.h>

#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {
namespace {

// A name of the same file that `symbol` renamed to `name` would clash with or hide.
const SymbolRecord* clash(const std::vector<SymbolRecord>& symbols, const SymbolRecord& symbol,
                          const std::string& name) {
  const std::string& file = symbol.definition.file;
  const SymbolRecord* rule = rule_around(symbols, file, symbol.definition.line, symbol.definition.column);
  const bool local = symbol.kind != SymbolKind::param && symbol.kind != SymbolKind::rule;
  for (const SymbolRecord& s : symbols) {
    if (s.name != name || !same_file(s.definition.file, file)) continue;
    if (s.kind == SymbolKind::rule) {
      if (symbol.kind == SymbolKind::rule) return &s;
    } else if (s.kind == SymbolKind::param) {
      if (symbol.kind != SymbolKind::rule) return &s;
    } else if (local || symbol.kind == SymbolKind::param) {
      // A parameter renamed to a rule's local name would be hidden in that rule.
      if (!local || rule_around(symbols, file, s.definition.line, s.definition.column) == rule) return &s;
    }
  }
  return nullptr;
}

bool is_keyword(const std::string& name) {
  for (const LanguageWord& w : language_words())
    if (w.kind == WordKind::keyword && w.name == name) return true;
  return false;
}

}  // namespace

Json prepare_rename(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  SymbolPlace place;
  const SymbolRecord* s = symbol_at(symbols_of(workspace, cursor), cursor, &place);
  if (!s) return nullptr;
  return {{"range", range_json(workspace, place)}, {"placeholder", s->name}};
}

Json rename(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const std::string name = params.at("newName").get<std::string>();
  const std::vector<SymbolRecord>& symbols = symbols_of(workspace, cursor);
  const SymbolRecord* s = symbol_at(symbols, cursor);
  if (!s) throw RequestError(kRequestFailed, "there is no parameter, rule, corner, node or let here to rename");
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  if (!std::regex_match(name, identifier))
    throw RequestError(kInvalidParams, fmt::format("'{}' is no name: a letter or _, then letters, digits and _", name));
  if (is_keyword(name)) throw RequestError(kInvalidParams, fmt::format("'{}' is a keyword of the language", name));
  if (const SymbolRecord* other = clash(symbols, *s, name))
    throw RequestError(kRequestFailed,
                       fmt::format("'{}' is already the {} of line {}; renaming '{}' to it would "
                                   "change what the file means",
                                   name, symbol_kind_name(other->kind), other->definition.line, s->name));
  Json changes = Json::object();
  for (const SymbolPlace& p : places_naming(workspace, *s)) {
    const std::string uri = workspace.uri_of(p.file);
    if (!changes.contains(uri)) changes[uri] = Json::array();
    changes[uri].push_back({{"range", range_json(workspace, p)}, {"newText", name}});
  }
  return {{"changes", std::move(changes)}};
}

}  // namespace anygeo::lsp
