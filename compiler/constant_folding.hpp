// Values known before the run: numbers, parameters and what is computed from them alone.
// Folding evaluates them in float32 in the order written, so a folded value is bit for bit
// what the runtime would have computed.
#pragma once

#include <optional>
#include <string>

#include "compiler/ast.hpp"
#include "compiler/scope.hpp"

namespace anygeo {

float apply_binary(char op, float a, float b);

std::optional<float> fold_constant(const ast::Expr& e, const Scope& scope);

// A comparison as the runtime's LT ... NE make it: "<", "<=", ">", ">=", "==" or "!=".
bool compare(const std::string& op, float a, float b);
// A guard known before the run: true (the rule takes every face) or false (it never runs).
std::optional<bool> fold_condition(const ast::Expr& e, const Scope& scope);

}  // namespace anygeo
