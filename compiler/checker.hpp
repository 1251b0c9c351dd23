// Name resolution and the semantic checks of one file: unknown and duplicate names, node and
// scalar kinds, face sizes, repeated corners, constant division by zero, unused nodes. What spans
// files (one rule per polygon size, imports) is the linker's.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/scope.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

struct CheckedModule {
  std::unique_ptr<Scope> globals = std::make_unique<Scope>();
  std::vector<std::unique_ptr<Scope>> rule_scopes;  // parallel to the module's rules
  std::vector<std::vector<std::array<float, 3>>> start;
  std::vector<Parameter> params;
};

CheckedModule check(const ast::Module& module, const std::vector<ParamOverride>& overrides, Diagnostics& diagnostics);
// Whether a checked rule's guard is false for every face, and what to warn of it: a `<P...>` rule
// is warned of only when that holds at every size it takes.
bool never_runs(const ast::Rule& rule, const Scope& scope);
std::string never_runs_message(const ast::Rule& rule);
// One rule, checked in a scope of its own under `parent`: a `<P...>` rule's specialisation for one
// size (compiler/specialisation.hpp), under the scope its file gave the rule as written.
std::unique_ptr<Scope> check_rule(const ast::Rule& rule, const Scope& parent, Diagnostics& diagnostics);
// The file-level scope of parameters alone, for a facade.
std::unique_ptr<Scope> check_params(const std::vector<ast::Param>& params, const std::vector<ParamOverride>& overrides,
                                    Diagnostics& diagnostics);

// A value needed before the run (an import's argument): its names checked in `scope`, then folded;
// nothing when it is not constant.
std::optional<float> check_constant(const ast::Expr& e, Scope& scope, Diagnostics& diagnostics);

}  // namespace anygeo
