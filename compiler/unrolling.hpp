// `<P...>` rules, for any polygon: written once, with elements (`P[i + 1]`), spreads (`P...`),
// loops over the corners (`for i { ... }`) and node arrays (`node e[i] = ...`), and compiled once
// per size as the plain rule that unrolling makes of them, so that its bytecode is straight-line
// and equals the same rule written out for that size.
#pragma once

#include <vector>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"

namespace anygeo {

// What can be judged of elements, spreads and loops before any size is chosen, reported once at
// the place written: none in a fixed-size rule; in a `<P...>` rule, indices over the loop variable
// in its loop, `n` and integer literals only, no loop in a loop, a loop variable that hides no
// name, names declared in a loop as elements and only there, arrays read by element or spread.
// False when it reported an error.
bool check_polygon_syntax(const ast::Rule& rule, const std::vector<ast::Param>& params, Diagnostics& diagnostics);

// The `<P...>` rule for `size` corners, as a fixed-size rule: corners `P[0]` .. `P[size-1]`, array
// elements named the same way (`e[2]`), loops repeated for i = 0 .. size-1, indices folded modulo
// size, `n` and the loop variable replaced by numbers. Names keep the positions written, so that
// the checker's messages point into the written rule. `rule` passed check_polygon_syntax.
ast::Rule unroll(const ast::Rule& rule, int size);

}  // namespace anygeo
