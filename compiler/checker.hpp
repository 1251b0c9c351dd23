// Name resolution and the semantic checks: unknown and duplicate names, node and scalar kinds,
// face sizes, repeated corners, one rule per polygon size, constant division by zero, unused nodes.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/scope.hpp"

namespace anygeo {

struct ParamOverride {
  std::string name;
  float value;
};

struct CheckedModule {
  std::unique_ptr<Scope> globals = std::make_unique<Scope>();
  std::vector<std::unique_ptr<Scope>> rule_scopes;  // parallel to the module's rules
  std::vector<std::vector<std::array<float, 3>>> start;
};

CheckedModule check(const ast::Module& module, const std::vector<ParamOverride>& overrides, Diagnostics& diagnostics);

}  // namespace anygeo
