// The analysis of a rule file: a compile that records the names its checks define and resolve
// (compiler/name_table.hpp), made into symbols with their places.
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "api/program_state.hpp"
#include "compiler/name_table.hpp"

namespace anygeo {
namespace {

SymbolKind symbol_kind(NameKind kind) {
  switch (kind) {
    case NameKind::param: return SymbolKind::param;
    case NameKind::rule: return SymbolKind::rule;
    case NameKind::corner: return SymbolKind::corner;
    case NameKind::node: return SymbolKind::node;
    case NameKind::let: return SymbolKind::let;
    case NameKind::loop: return SymbolKind::loop;
  }
  return SymbolKind::node;
}

// A place, comparable: the file by its name (a file imported twice, with other arguments, is one
// file to its editor) and the byte.
using PlaceKey = std::tuple<std::string, std::size_t>;
PlaceKey key_of(const NamePlace& place) { return {place.source->name(), place.pos.byte}; }

SymbolPlace place_of(const NamePlace& place, std::size_t length) {
  return {place.source->name(), place.pos.line, place.pos.column, place.pos.column + length};
}

}  // namespace

const char* symbol_kind_name(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::param: return "param";
    case SymbolKind::rule: return "rule";
    case SymbolKind::corner: return "corner";
    case SymbolKind::node: return "node";
    case SymbolKind::let: return "let";
    case SymbolKind::loop: return "loop";
  }
  return "";
}

Analysis analyze(const std::string& name, std::string text, const std::vector<ParamOverride>& defines,
                 const SourceReader& read) {
  // The state outlives the places the table points into: the program keeps it, or this function.
  const auto state = std::make_shared<Program::State>(Source(name, std::move(text)));
  NameTable names;
  Analysis out;
  out.compiled = compile_into(state, defines, read, &names);
  // Definitions once each (a rule for any polygon defines its names once per size), in order.
  std::map<PlaceKey, std::size_t> symbol_at;
  for (const NameDefinition& d : names.definitions) {
    if (symbol_at.count(key_of(d.at))) continue;
    symbol_at[key_of(d.at)] = out.symbols.size();
    out.symbols.push_back({d.name, symbol_kind(d.kind), place_of(d.at, d.name.size()), {}, d.detail});
  }
  std::set<PlaceKey> seen;
  for (const NameUse& u : names.uses) {
    const auto symbol = symbol_at.find(key_of(u.definition));
    if (symbol == symbol_at.end() || !seen.insert(key_of(u.at)).second) continue;
    out.symbols[symbol->second].uses.push_back(place_of(u.at, u.length));
  }
  for (SymbolRecord& s : out.symbols)
    std::sort(s.uses.begin(), s.uses.end(), [](const SymbolPlace& a, const SymbolPlace& b) {
      return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
    });
  return out;
}

}  // namespace anygeo
