// Checked AST to register bytecode. Each construction becomes one fused instruction that computes
// exactly the seed's float32 expression (w*A + (1-w)*B, (A+B+...)/n, z + s): lowering never
// reorders or re-associates arithmetic, and it folds only what constant_folding proves constant.
#pragma once

#include "compiler/ast.hpp"
#include "program/bytecode.hpp"
#include "compiler/checker.hpp"

namespace anygeo {

RuleProgram lower_rule(const ast::Rule& rule, const Scope& scope);

}  // namespace anygeo
