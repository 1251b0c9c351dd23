// The sizes a `<P...>` rule is compiled for, and its program for each (compiler/unrolling.hpp
// makes the rule of each size). A rule for any polygon takes, by size, only the sizes that no
// fixed-size rule takes: every size 3..64 that the start shape reaches through the rules'
// children, where a specialisation's errors are the file's errors, and every other size whose
// specialisation compiles, for the faces of a mesh.
#pragma once

#include "compiler/diagnostics.hpp"
#include "compiler/linker.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

// Appends the specialisations of `linked`'s `<P...>` rules to `out.rules` (after the fixed-size
// rules, which `out` already holds, with their rules_for_size) and offers each size that no
// fixed-size rule takes to the first `<P...>` rule, where it compiles. Errors and warnings of
// the specialisations are reported once each, at the place written, whatever the number of sizes.
void specialise_any_polygon_rules(const LinkedSubdivision& linked, Subdivision& out, Diagnostics& diagnostics);

}  // namespace anygeo
