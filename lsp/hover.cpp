// Hover: what a name is (its declaration as written, a parameter's value as run, a rule's corners
// and expectations), or what a word of the language means.
#include <filesystem>

#include <fmt/format.h>

#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {
namespace {

const char* kind_word(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::param: return "parameter";
    case SymbolKind::rule: return "rule";
    case SymbolKind::corner: return "corner";
    case SymbolKind::node: return "node";
    case SymbolKind::let: return "scalar";
    case SymbolKind::loop: return "loop variable";
  }
  return "";
}

std::string code_block(std::string_view code) { return fmt::format("```anygeo\n{}\n```", code); }

std::string symbol_markdown(const SymbolRecord& s, const Cursor& cursor) {
  std::string where;
  if (!same_file(s.definition.file, cursor.path))
    where = fmt::format(", from {}", std::filesystem::path(s.definition.file).filename().string());
  const std::size_t uses = s.uses.size();
  return fmt::format("{}\n\n{} `{}`{}, line {}; {}", code_block(s.detail), kind_word(s.kind), s.name, where,
                     s.definition.line,
                     uses == 0   ? std::string("never used")
                     : uses == 1 ? std::string("used once")
                                 : fmt::format("used {} times", uses));
}

const LanguageWord* word_named(std::string_view name) {
  for (const LanguageWord& w : language_words())
    if (w.name == name) return &w;
  return nullptr;
}

}  // namespace

Json hover(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  SymbolPlace place;
  if (const SymbolRecord* s = symbol_at(symbols_of(workspace, cursor), cursor, &place))
    return {{"contents", {{"kind", "markdown"}, {"value", symbol_markdown(*s, cursor)}}},
            {"range", range_json(workspace, place)}};
  const std::string& text = cursor.document->text();
  const auto [start, end] = word_around(text, cursor.offset);
  if (start == end) return nullptr;
  const LanguageWord* word = word_named(std::string_view(text).substr(start, end - start));
  if (!word) return nullptr;
  const auto [line, column] = cursor.document->index().line_column(start);
  return {{"contents",
           {{"kind", "markdown"}, {"value", fmt::format("{}\n\n{}", code_block(word->written), word->meaning)}}},
          {"range", cursor.document->index().range(line, column, column + (end - start), workspace.encoding)}};
}

}  // namespace anygeo::lsp
