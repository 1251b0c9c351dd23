// Checked AST to register bytecode. Each construction becomes one fused instruction that computes
// exactly the seed's float32 expression (w*A + (1-w)*B, (A+B+...)/n, z + s): lowering never
// reorders or re-associates arithmetic, and it folds only what constant_folding proves constant.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/checker.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

// What the names of face statements (`-> Frame`, `material "brass"`) become in the subdivision.
struct ChildNames {
  // A label's rule program for a child of `size` corners (of a `<P...>` rule, its specialisation
  // for that size), as compiler/specialisation.hpp numbers it.
  std::function<std::uint32_t(const std::string& label, std::size_t size)> rule;
  std::vector<std::string> materials{std::string()};  // Subdivision::materials, in the order met
  std::uint32_t material(const std::string& name);
};

RuleProgram lower_rule(const ast::Rule& rule, const Scope& scope, ChildNames& names);

}  // namespace anygeo
