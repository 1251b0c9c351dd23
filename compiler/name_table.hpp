// The names of a compile as its checks resolve them: each definition (a parameter, a rule, a
// rule's corners, nodes, lets and loop variables) and each use with the definition it resolves to, across the
// files a file imports. Recorded only when a front end asks (Diagnostics::record_names): what an
// editor answers go to definition, find references and rename from (api/analysis.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "program/source.hpp"

namespace anygeo {

enum class NameKind { param, rule, corner, node, let, loop };

// Where a name is written: its file (kept by the compile's Diagnostics) and its first character.
struct NamePlace {
  const Source* source = nullptr;
  SourcePos pos;
};

struct NameDefinition {
  std::string name;
  NameKind kind;
  NamePlace at;
  // What an editor's hover says of it: the declaration as written, a parameter's value as run, a
  // corner's rule, a rule's expectation.
  std::string detail;
};

struct NameUse {
  NamePlace at;
  std::size_t length = 0;  // of the name as written there
  NamePlace definition;
};

// A rule for any polygon is checked once per size, unrolled: the same definitions and uses come
// once per size, at the same places.
struct NameTable {
  std::vector<NameDefinition> definitions;
  std::vector<NameUse> uses;
};

// An array's name, without the element an unrolled loop gave it: "e" of "e[2]".
inline std::string_view base_name(std::string_view name) { return name.substr(0, name.find('[')); }

}  // namespace anygeo
