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
  }
  return std::nullopt;
}

}  // namespace anygeo
