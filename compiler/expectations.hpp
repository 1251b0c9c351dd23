// `expect` blocks checked for sense: known rules, countable things, no count given twice. What
// they say (program/expectation.hpp) is verified by `anygeo-run FILE --check`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "program/expectation.hpp"

namespace anygeo {

// "4 triangles", "1 octagon", "9-gons" -> the size; "faces" and "nodes" -> the constants above.
std::optional<int> counted_thing(const std::string& unit);

// Checks one block; `rules` are the names of the rules visible where it is written, and the
// result's `rule` indexes them.
std::optional<Expectation> check_expectation(const ast::Expectation& block, const std::vector<std::string>& rules,
                                             Diagnostics& diagnostics);

}  // namespace anygeo
