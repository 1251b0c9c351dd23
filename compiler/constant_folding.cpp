#include "compiler/constant_folding.hpp"

#include <cmath>

#include "compiler/functions.hpp"

namespace anygeo {

float apply_binary(char op, float a, float b) {
  switch (op) {
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
    default: return a / b;
  }
}

std::optional<float> fold_constant(const ast::Expr& e, const Scope& scope) {
  using Kind = ast::Expr::Kind;
  switch (e.kind) {
    case Kind::number: return e.number;
    case Kind::name: {
      const Symbol* s = scope.find(e.text);
      return s ? s->constant : std::nullopt;
    }
    case Kind::component: return std::nullopt;
    case Kind::negate: {
      auto v = fold_constant(*e.operands[0], scope);
      return v ? std::optional<float>(-*v) : std::nullopt;
    }
    case Kind::binary: {
      auto a = fold_constant(*e.operands[0], scope);
      auto b = fold_constant(*e.operands[1], scope);
      return a && b ? std::optional<float>(apply_binary(e.op, *a, *b)) : std::nullopt;
    }
    case Kind::call: {
      const FunctionInfo* f = find_function(e.text);
      if (!f || f->function != Function::sqrt || e.operands.size() != 1) return std::nullopt;
      auto v = fold_constant(*e.operands[0], scope);
      return v ? std::optional<float>(std::sqrt(*v)) : std::nullopt;
    }
    case Kind::compare:
    case Kind::logical:
    case Kind::negation: return std::nullopt;  // a condition, not a scalar
  }
  return std::nullopt;
}

bool compare(const std::string& op, float a, float b) {
  if (op == "<") return a < b;
  if (op == "<=") return a <= b;
  if (op == ">") return a > b;
  if (op == ">=") return a >= b;
  if (op == "==") return a == b;
  return a != b;
}

std::optional<bool> fold_condition(const ast::Expr& e, const Scope& scope) {
  using Kind = ast::Expr::Kind;
  switch (e.kind) {
    case Kind::compare: {
      auto a = fold_constant(*e.operands[0], scope);
      auto b = fold_constant(*e.operands[1], scope);
      return a && b ? std::optional<bool>(compare(e.text, *a, *b)) : std::nullopt;
    }
    case Kind::logical: {
      // false and c, true or c: known whatever c is.
      const bool is_and = e.text == "and";
      auto a = fold_condition(*e.operands[0], scope);
      auto b = fold_condition(*e.operands[1], scope);
      if (a && *a != is_and) return a;
      if (b && *b != is_and) return b;
      return a && b ? std::optional<bool>(is_and) : std::nullopt;
    }
    case Kind::negation: {
      auto a = fold_condition(*e.operands[0], scope);
      return a ? std::optional<bool>(!*a) : std::nullopt;
    }
    default: return std::nullopt;
  }
}

}  // namespace anygeo
