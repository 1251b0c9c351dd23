#include "lsp/symbol_lookup.hpp"

#include <algorithm>
#include <cctype>
#include <tuple>

#include "lsp/features.hpp"

namespace anygeo::lsp {
namespace {

bool covers(const SymbolPlace& place, const Cursor& cursor) {
  return place.line == cursor.line && same_file(place.file, cursor.path) && cursor.column >= place.column &&
         cursor.column <= place.end_column;
}

}  // namespace

bool word_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

Cursor cursor_of(Workspace& workspace, const Json& params) {
  Cursor c;
  c.uri = params.at("textDocument").at("uri").get<std::string>();
  c.document = workspace.document(c.uri);
  if (!c.document) throw RequestError(kInvalidParams, "the document is not open: " + c.uri);
  c.path = normal_path(path_of_uri(c.uri));
  if (params.contains("position")) {
    c.offset = c.document->index().offset(params["position"], workspace.encoding);
    std::tie(c.line, c.column) = c.document->index().line_column(c.offset);
  }
  return c;
}

bool same_file(const std::string& a, const std::string& b) { return normal_path(a) == normal_path(b); }

bool same_place(const SymbolPlace& a, const SymbolPlace& b) {
  return a.line == b.line && a.column == b.column && same_file(a.file, b.file);
}

const SymbolRecord* symbol_at(const std::vector<SymbolRecord>& symbols, const Cursor& cursor, SymbolPlace* place) {
  for (const SymbolRecord& s : symbols) {
    const auto hit = [&](const SymbolPlace& p) {
      if (!covers(p, cursor)) return false;
      if (place) *place = p;
      return true;
    };
    if (hit(s.definition) || std::any_of(s.uses.begin(), s.uses.end(), hit)) return &s;
  }
  return nullptr;
}

const std::vector<SymbolRecord>& symbols_of(Workspace& workspace, const Cursor& cursor) {
  const Analysis& analysis = workspace.analysis(cursor.uri);
  return analysis.symbols.empty() ? workspace.recent_symbols(cursor.uri) : analysis.symbols;
}

std::vector<SymbolPlace> places_naming(Workspace& workspace, const SymbolRecord& symbol) {
  std::vector<SymbolPlace> out = {symbol.definition};
  const auto add = [&](const SymbolPlace& p) {
    if (std::none_of(out.begin(), out.end(), [&](const SymbolPlace& o) { return same_place(o, p); })) out.push_back(p);
  };
  for (const SymbolPlace& u : symbol.uses) add(u);
  // A corner, node or let is its rule's alone; params and rules reach the files that import them.
  if (symbol.kind == SymbolKind::param || symbol.kind == SymbolKind::rule)
    for (const std::string& file : workspace.rule_files())
      for (const SymbolRecord& s : workspace.analysis_of_path(file).symbols)
        if (s.kind == symbol.kind && same_place(s.definition, symbol.definition))
          for (const SymbolPlace& u : s.uses) add(u);
  std::sort(out.begin(), out.end(), [](const SymbolPlace& a, const SymbolPlace& b) {
    return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
  });
  return out;
}

Json range_json(Workspace& workspace, const SymbolPlace& place) {
  return workspace.lines_of(place.file).range(place.line, place.column, place.end_column, workspace.encoding);
}

Json location_json(Workspace& workspace, const SymbolPlace& place) {
  return {{"uri", workspace.uri_of(place.file)}, {"range", range_json(workspace, place)}};
}

const SymbolRecord* rule_around(const std::vector<SymbolRecord>& symbols, const std::string& path, std::size_t line,
                                std::size_t column) {
  const SymbolRecord* out = nullptr;
  for (const SymbolRecord& s : symbols) {
    if (s.kind != SymbolKind::rule || !same_file(s.definition.file, path)) continue;
    const auto at = std::tie(s.definition.line, s.definition.column);
    if (at <= std::tie(line, column) && (!out || at > std::tie(out->definition.line, out->definition.column))) out = &s;
  }
  return out;
}

std::pair<std::size_t, std::size_t> word_around(const std::string& text, std::size_t offset) {
  std::size_t start = std::min(offset, text.size()), end = start;
  while (start > 0 && word_character(text[start - 1])) --start;
  while (end < text.size() && word_character(text[end])) ++end;
  return {start, end};
}

}  // namespace anygeo::lsp
