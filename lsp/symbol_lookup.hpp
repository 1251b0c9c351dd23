// Finding a symbol of the analysis under the editor's cursor, and every place that names it
// across the workspace's files.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "lsp/workspace.hpp"

namespace anygeo::lsp {

// A request's textDocument and position, in the library's terms.
struct Cursor {
  std::string uri, path;  // the path normal
  const TextDocument* document = nullptr;
  std::size_t offset = 0, line = 0, column = 0;  // a byte offset, the 1-based line and byte column
};
// Throws RequestError where the document is not open.
Cursor cursor_of(Workspace& workspace, const Json& params);

bool same_file(const std::string& a, const std::string& b);
bool same_place(const SymbolPlace& a, const SymbolPlace& b);

// The symbol named at the cursor, by its definition or a use (the cursor just past a name too).
const SymbolRecord* symbol_at(const std::vector<SymbolRecord>& symbols, const Cursor& cursor,
                              SymbolPlace* place = nullptr);
// The symbols of the document's analysis, or of its last that had any while it has none.
const std::vector<SymbolRecord>& symbols_of(Workspace& workspace, const Cursor& cursor);

// The definition and uses of `symbol` as every rule file of the workspace that reaches it sees
// them: an imported rule's uses in the files importing it too. Each place once, in file order.
std::vector<SymbolPlace> places_naming(Workspace& workspace, const SymbolRecord& symbol);

// {"uri", "range"} of a place, the columns converted with that file's text.
Json location_json(Workspace& workspace, const SymbolPlace& place);
Json range_json(Workspace& workspace, const SymbolPlace& place);

// The rule of `path` whose body a place is in: the last defined before it (rules do not nest,
// and a rule's corners, nodes and lets follow its name). Null above the first rule.
const SymbolRecord* rule_around(const std::vector<SymbolRecord>& symbols, const std::string& path, std::size_t line,
                                std::size_t column);

// A character of a name or a number, as the language spells them.
bool word_character(char c);

// The identifier the byte offset is in or just after ("" where none): [start, end).
std::pair<std::size_t, std::size_t> word_around(const std::string& text, std::size_t offset);

}  // namespace anygeo::lsp
