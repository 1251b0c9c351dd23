// Completion: what may be written at the cursor. After `->` the rules and keep/drop; in an
// import's argument list the imported file's parameters; in an `expect` block what it counts; in
// a rule its statements, constructions, functions, per-face values, the parameters and the
// rule's own names defined above the cursor; between items the top-level keywords.
#include <filesystem>
#include <regex>
#include <set>

#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {
namespace {

// The protocol's CompletionItemKind.
enum ItemKind {
  kFunction = 3,
  kField = 5,
  kVariable = 6,
  kClass = 7,
  kProperty = 10,
  kUnit = 11,
  kKeyword = 14,
  kConstant = 21
};

// Where the cursor is, from a scan of the text before it: comments and strings skipped, braces
// counted, and the top-level keyword whose block the cursor is in.
struct Place {
  bool in_comment_or_string = false;
  int depth = 0;
  std::string block;     // "rule", "start", "expect" or "" (between items)
  std::size_t item = 0;  // where the top-level item around the cursor begins
};

Place place_before(const std::string& text, std::size_t end) {
  Place p;
  std::string last_keyword;
  for (std::size_t i = 0; i < end;) {
    const char c = text[i];
    if (c == '#' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/') || c == '"') {
      const bool string = c == '"';
      std::size_t close = string ? text.find_first_of("\"\n", i + 1) : text.find('\n', i);
      if (close == std::string::npos) close = text.size();
      if (end <= close) {
        p.in_comment_or_string = true;
        return p;
      }
      i = close + 1;
      continue;
    }
    if (word_character(c)) {
      std::size_t j = i;
      while (j < text.size() && word_character(text[j])) ++j;
      const std::string word = text.substr(i, j - i);
      // `default rule` and `expect rule` are one item each, begun at their first word.
      const bool continues = word == "rule" && (last_keyword == "default" || last_keyword == "expect");
      if (p.depth == 0 && !continues &&
          (word == "rule" || word == "default" || word == "start" || word == "expect" || word == "param" ||
           word == "import")) {
        p.item = i;
        last_keyword = word == "default" ? "rule" : word;
      }
      i = j;
      continue;
    }
    if (c == '{' && ++p.depth == 1)
      p.block = last_keyword == "rule" || last_keyword == "start" || last_keyword == "expect" ? last_keyword : "";
    if (c == '}' && p.depth > 0 && --p.depth == 0) p.block.clear();
    ++i;
  }
  return p;
}

Json item(std::string_view label, int kind, std::string_view detail, std::string_view documentation = {}) {
  Json out = {{"label", label}, {"kind", kind}, {"detail", detail}};
  if (!documentation.empty()) out["documentation"] = {{"kind", "markdown"}, {"value", documentation}};
  return out;
}

void add_words(Json& items, const std::set<std::string_view>& names, WordKind kind) {
  for (const LanguageWord& w : language_words())
    if (w.kind == kind && (names.empty() || names.count(w.name)))
      items.push_back(item(w.name,
                           kind == WordKind::keyword      ? kKeyword
                           : kind == WordKind::face_value ? kProperty
                                                          : kFunction,
                           w.written, w.meaning));
}

int item_kind(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::param: return kConstant;
    case SymbolKind::rule: return kClass;
    case SymbolKind::corner: return kField;
    case SymbolKind::node:
    case SymbolKind::let:
    case SymbolKind::loop: return kVariable;
  }
  return kVariable;
}

void add_symbol(Json& items, std::set<std::string>& seen, const SymbolRecord& s) {
  if (seen.insert(s.name).second) items.push_back(item(s.name, item_kind(s.kind), s.detail));
}

// The rules the file may send a face to or expect things of: its own and those it imports.
void add_rules(Json& items, const std::vector<SymbolRecord>& symbols, const std::string& path) {
  std::set<std::string> seen;
  for (const SymbolRecord& s : symbols) {
    if (s.kind != SymbolKind::rule) continue;
    const bool here =
        same_file(s.definition.file, path) ||
        std::any_of(s.uses.begin(), s.uses.end(), [&](const SymbolPlace& u) { return same_file(u.file, path); });
    if (here) add_symbol(items, seen, s);
  }
}

// The parameters, and in a rule the names its corners, nodes and lets define above the cursor.
void add_names_in_scope(Json& items, const std::vector<SymbolRecord>& symbols, const Cursor& cursor, bool in_rule) {
  std::set<std::string> seen;
  const SymbolRecord* rule = in_rule ? rule_around(symbols, cursor.path, cursor.line, cursor.column) : nullptr;
  for (const SymbolRecord& s : symbols) {
    if (!same_file(s.definition.file, cursor.path)) continue;
    if (s.kind == SymbolKind::param) add_symbol(items, seen, s);
    if (!rule || s.kind == SymbolKind::param || s.kind == SymbolKind::rule) continue;
    const bool above = std::tie(s.definition.line, s.definition.column) < std::tie(cursor.line, cursor.column);
    if (above && rule_around(symbols, cursor.path, s.definition.line, s.definition.column) == rule &&
        !(s.definition.line == cursor.line && cursor.column <= s.definition.end_column))
      add_symbol(items, seen, s);
  }
}

}  // namespace

Json completion(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const std::string& text = cursor.document->text();
  const std::size_t word_start = word_around(text, cursor.offset).first;
  const Place place = place_before(text, word_start);
  Json items = Json::array();
  if (place.in_comment_or_string) return items;
  const std::vector<SymbolRecord>& symbols = symbols_of(workspace, cursor);
  const std::string before = text.substr(place.item, word_start - place.item);
  std::smatch m;

  static const std::regex after_arrow(R"re(->\s*$)re");
  static const std::regex import_arguments(R"re(^import\b[^"]*\bfrom\s*"([^"]*)"\s*\(([^)]*)$)re");
  static const std::regex expect_rule(R"re(^expect\s+rule\s+$)re");
  if (std::regex_search(before, after_arrow)) {
    add_rules(items, symbols, cursor.path);
    add_words(items, {"keep", "drop"}, WordKind::keyword);
  } else if (place.depth == 0 && std::regex_search(before, m, import_arguments)) {
    const std::string imported = (std::filesystem::path(cursor.path).parent_path() / m[1].str()).string();
    std::set<std::string> seen;
    for (const SymbolRecord& s : workspace.analysis_of_path(imported).symbols)
      if (s.kind == SymbolKind::param && same_file(s.definition.file, imported)) add_symbol(items, seen, s);
  } else if (place.depth == 0 && std::regex_search(before, expect_rule)) {
    add_rules(items, symbols, cursor.path);
  } else if (place.block == "expect") {
    for (int size = kMinFaceSize; size <= 8; ++size)
      items.push_back(item(size_name(size), kUnit, "faces of " + std::to_string(size) + " corners"));
    items.push_back(item("faces", kUnit, "all faces"));
    items.push_back(item("nodes", kUnit, "the nodes a rule builds, as the seed's allNodes counts them"));
    add_words(items, {"tiles"}, WordKind::keyword);
  } else if (place.block == "rule") {
    add_words(items, {"let", "node", "aux", "face", "for", "material"}, WordKind::keyword);
    add_words(items, {}, WordKind::construction);
    add_words(items, {}, WordKind::function);
    add_words(items, {}, WordKind::face_value);
    add_names_in_scope(items, symbols, cursor, true);
  } else if (place.block == "start") {
    add_words(items, {"face"}, WordKind::keyword);
    add_words(items, {"sqrt"}, WordKind::function);
    add_names_in_scope(items, symbols, cursor, false);
  } else {
    const bool item_start = before.find_first_not_of(" \t\r\n") == std::string::npos || place.item == word_start;
    if (item_start || std::regex_search(before, std::regex(R"re(\n\s*$)re"))) {
      add_words(items, {"param", "import", "start", "rule", "default", "expect"}, WordKind::keyword);
    } else {
      // Within a parameter's value, a range, a guard.
      add_words(items, {"in", "when", "and", "or", "not"}, WordKind::keyword);
      add_words(items, {}, WordKind::function);
      add_words(items, {}, WordKind::face_value);
      add_names_in_scope(items, symbols, cursor, false);
    }
  }
  return items;
}

}  // namespace anygeo::lsp
