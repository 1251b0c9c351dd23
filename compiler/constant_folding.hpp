// Values known before the run: numbers, parameters and what is computed from them alone.
// Folding evaluates them in float32 in the order written, so a folded value is bit for bit
// what the runtime would have computed.
#pragma once

#include <optional>

#include "compiler/ast.hpp"
#include "compiler/scope.hpp"

namespace anygeo {

float apply_binary(char op, float a, float b);

std::optional<float> fold_constant(const ast::Expr& e, const Scope& scope);

}  // namespace anygeo
