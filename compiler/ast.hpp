// The abstract syntax trees of a rule file and of a facade, every piece carrying where it was written.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "program/source.hpp"

namespace anygeo::ast {

struct Expr;

// A name as written. In `<P...>` rules it may be an element, `P[i + 1]` (`index`, an integer
// expression over the loop variable, `n` and literals), or a whole array spread, `P...`; unrolling
// (compiler/unrolling.hpp) turns both into plain names such as `P[1]`. Shared, so names stay values.
struct Name {
  std::string text;
  SourcePos pos;
  std::shared_ptr<const Expr> index{};
  bool spread = false;
};

// Scalar expressions (the shift, the weights, parameter values) and a guard's conditions, which
// are 1 or 0 where they stand.
struct Expr {
  enum class Kind {
    number,     // 0.66
    name,       // a parameter, a `let`, or (as a call argument) a node
    component,  // A.x
    negate,     // -e
    binary,     // a + b, a - b, a * b, a / b
    call,       // sqrt(e), length(N), length_xy(N), distance(N, M), distance_xy(N, M), random(k)
    compare,    // a < b, a <= b, a > b, a >= b, a == b, a != b: `text` is the operator
    logical,    // c and d, c or d: `text` is the word
    negation,   // not c
  };
  Kind kind;
  SourcePos pos;
  float number = 0;
  std::string text;  // the number as written, the name, the function, or the comparison or logic word
  char op = 0;       // the binary operator, or the component letter
  std::vector<std::unique_ptr<Expr>> operands;
  std::shared_ptr<const Expr> index{};  // a name or component of an element: P[i].x
};
using ExprPtr = std::unique_ptr<Expr>;

// How a node is built from earlier nodes.
struct Construction {
  enum class Kind {
    copy,      // node a = A
    edge,      // edge(A, B, w): w*A + (1-w)*B
    centroid,  // centroid(A, B, ...): (A + B + ...)/n
    mid,       // mid(A, B): (A + B)/2
    point,     // point(x, y, z)
  };
  Kind kind;
  SourcePos pos;
  std::vector<Name> nodes;
  std::vector<ExprPtr> scalars;  // the weight of edge, the coordinates of point
};

// `name` may have an index (`node e[i] = ...`, `let d[i] = ...`): an array's element, in a loop.
struct NodeDecl {
  bool auxiliary = false;  // `aux`: only builds other nodes, never a face corner
  Name name;
  Construction value;
  ExprPtr shift;        // `+ s`: added to z after the point is formed; may be null
  std::string written;  // the statement as written, its spaces run together: what an editor's hover shows
};

struct LetDecl {
  Name name;
  ExprPtr value;
  std::string written;  // as NodeDecl's
};

// Where a face statement's child goes: `-> Frame`, `-> keep`, `-> drop`, or (none) to the rules
// for its size.
struct FaceTarget {
  enum class Kind { none, rule, keep, drop };
  Kind kind = Kind::none;
  Name label;  // the rule's name (or the word keep or drop), where written
};

struct FaceDecl {
  SourcePos pos;
  std::vector<Name> corners;
  FaceTarget target;
  std::optional<Name> material;  // `material "NAME"`: the name without quotes, at its opening quote
};

struct ForStatement;
using Statement = std::variant<LetDecl, NodeDecl, FaceDecl, ForStatement>;

// for i { ... }: its statements once per corner of a `<P...>` rule, i = 0 .. n-1.
struct ForStatement {
  SourcePos pos;
  Name variable;
  std::vector<Statement> body;
};

struct Rule {
  Name name;
  bool is_default = false;    // `default rule`: the fallback of its size's chain
  std::vector<Name> corners;  // empty for `<P...>`
  bool any_polygon = false;   // `<P...>`: specialised for each size it takes (compiler/unrolling.hpp)
  Name polygon;               // P, the name `<P...>` binds
  ExprPtr guard;              // `when CONDITION`, or none
  std::vector<Statement> body;
};

struct Param {
  Name name;
  ExprPtr value;
  ExprPtr min, max;     // `in MIN .. MAX`, or none
  std::string written;  // as NodeDecl's
};

struct StartFace {
  SourcePos pos;
  std::vector<std::array<ExprPtr, 3>> points;
};

// import Q10 from "lib/q10.rules" (u = 0.25): the named rules of another file, with its
// parameters set (in this file's terms) for this use.
struct ImportArgument {
  Name name;
  ExprPtr value;
};

struct Import {
  SourcePos pos;
  std::vector<Name> rules;
  std::string path;
  SourcePos path_pos;
  std::vector<ImportArgument> arguments;
};

// expect rule Q12 { 4 triangles, 1 octagon, 12 nodes, tiles }, expect rule Fan <6> { ... } (a
// `<P...>` rule on a hexagon) or expect generation 3 { ... }.
struct ExpectedCount {
  SourcePos pos;
  std::string value;  // the digits as written: checked for range by the compiler
  std::string unit;   // the word as written
};

struct Expectation {
  SourcePos pos;
  bool of_rule = false;  // otherwise of a generation
  Name rule;
  std::string size;  // `<6>`: the digits as written, empty where the rule's own size is meant
  SourcePos size_pos;
  std::string generation;  // digits as written
  SourcePos generation_pos;
  std::vector<ExpectedCount> counts;
  std::optional<SourcePos> tiles;
};

// Facades. `columns 22 of bay` (count and size) or `rows (lower, upper)` (each size).
struct Tracks {
  SourcePos pos;
  std::string count;  // digits, for `N of SIZE`; empty for a list
  std::vector<ExprPtr> sizes;
};

// `3`, `3..7`, `1..22 every 2`: 1-based, inclusive.
struct Range {
  SourcePos pos;
  std::string first, last, step;  // digits as written; last and step may be empty
};

struct Panel {
  SourcePos pos;
  bool all = false;
  std::optional<Range> columns, rows, faces;
  std::optional<Import> use;  // its `rules` are empty: a panel takes the whole file
  ExprPtr generation;
  SourcePos generation_pos;
  char mirror = 0;  // 'x', 'y', or 0 when not said
  std::optional<int> rotate;
};

struct Module {
  std::vector<Param> params;
  std::vector<Import> imports;
  std::vector<Expectation> expectations;
  std::vector<Rule> rules;
  std::vector<StartFace> start;  // empty: the seed's unit quad
  std::optional<SourcePos> start_pos;
};

// An item of a rule file written in a facade: where, and what it is ("rules", "imports", ...).
struct MisplacedItem {
  SourcePos pos;
  const char* what;
};

// A facade's layout (columns and rows, or a mesh) and its panel statements.
struct Facade {
  std::vector<Param> params;
  std::optional<Tracks> columns, rows;
  std::optional<Import> mesh;  // only its path is used
  std::vector<Panel> panels;
  std::vector<MisplacedItem> misplaced;
};

}  // namespace anygeo::ast
