// Text to AST: runs a PEGTL grammar (grammar/rules.hpp, grammar/facade.hpp) with the actions that
// build the tree.
#pragma once

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "program/source.hpp"

namespace anygeo {

// Deeper nesting than any hand-written rule needs; the limit keeps a hostile file from
// exhausting the parser's stack, which recurses once per level.
inline constexpr int kMaxExpressionDepth = 200;

// Each reports every syntax error it can find (recovering at the next statement or item); the
// tree is complete only when no error was reported.
ast::Module parse(const Source& source, Diagnostics& diagnostics);
ast::Facade parse_facade(const Source& source, Diagnostics& diagnostics);

}  // namespace anygeo
