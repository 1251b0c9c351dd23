// The rules' programs, and the sizes a `<P...>` rule is compiled for (compiler/unrolling.hpp
// makes the rule of each size). A rule for any polygon takes, by size, only the sizes that no
// fixed-size rule takes (the chain among the `<P...>` rules, the linker's rules_for_size[0]):
// every size 3..64 that the start shape reaches through the rules' children, where a
// specialisation's errors are the file's errors, and every other size whose specialisation
// compiles, for the faces of a mesh. A label to a `<P...>` rule takes its specialisation for the
// child's size, made for that label where no size takes it.
#pragma once

#include <vector>

#include "compiler/diagnostics.hpp"
#include "compiler/linker.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

// Fills `out.rules` (the fixed-size rules in linked order, then the `<P...>` rules'
// specialisations, rule by rule, size by size), `out.rules_for_size`, `out.materials` and
// `out.expectations`, whose rules become programs: an expectation of a `<P...>` rule takes its
// specialisation for the size expected, made for it if no face of that size takes the rule.
// Errors and warnings of the specialisations are reported once each, at the place written,
// whatever the number of sizes.
void lower_rules(const LinkedSubdivision& linked, Subdivision& out, Diagnostics& diagnostics);

}  // namespace anygeo
