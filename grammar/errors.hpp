// The message for each grammar rule that a `must` may require; the parser's control class raises
// it at the position where the rule was expected.
#pragma once

#include "grammar/facade.hpp"
#include "grammar/rules.hpp"

namespace anygeo::grammar {

template <typename Rule> inline constexpr const char* error_message = "syntax error";

// Both kinds of file.
template <typename Name> inline constexpr const char* error_message<declared_name<Name>> = "expected a name (letters, digits and '_', not starting with a digit, not a keyword)";
template <> inline constexpr const char* error_message<equals> = "expected '='";
template <typename Name> inline constexpr const char* error_message<expr<Name>> = "expected an expression";
template <typename Name> inline constexpr const char* error_message<unary<Name>> = "expected an operand";
template <typename Name> inline constexpr const char* error_message<product<Name>> = "expected an operand";
template <> inline constexpr const char* error_message<close_paren> = "expected ')'";
template <> inline constexpr const char* error_message<comma> = "expected ','";
template <> inline constexpr const char* error_message<component_letter> = "expected a coordinate after '.': x, y or z";
template <> inline constexpr const char* error_message<close_bracket> = "expected ']' closing the index";
template <typename Name> inline constexpr const char* error_message<call_args<Name>> = "expected the function's arguments";
template <> inline constexpr const char* error_message<import_path> = "expected the file to import from, in double quotes";
template <> inline constexpr const char* error_message<close_quote> = "expected '\"' closing the file name (it must end on the same line)";
template <typename Name> inline constexpr const char* error_message<import_argument<Name>> = "expected a parameter of the imported file, e.g. (w1 = 0.5)";
template <typename Name> inline constexpr const char* error_message<range_min<Name>> = "expected the range's lowest value, e.g. 'in 0 .. 1'";
template <> inline constexpr const char* error_message<range_dots> = "expected '..' between the range's lowest and highest values, e.g. 'in 0 .. 1'";
template <typename Name> inline constexpr const char* error_message<range_max<Name>> = "expected the range's highest value, e.g. 'in 0 .. 1'";
template <typename Name> inline constexpr const char* error_message<argument_name<Name>> = "expected the name of a parameter of the imported file";

// Rule files.
template <> inline constexpr const char* error_message<rules::item> = "expected 'param', 'import', 'start', 'rule' or 'expect'";
template <> inline constexpr const char* error_message<rules::facade_statement> = "columns, rows, mesh and panel make a facade: give the file the extension .facade";
template <> inline constexpr const char* error_message<rules::statement> = "expected a statement: 'let', 'node', 'aux' or 'face' (or '}' to close the rule)";
template <> inline constexpr const char* error_message<rules::rule_name> = "expected the rule's name, e.g. 'rule Q12 <A B C D> { ... }'";
template <> inline constexpr const char* error_message<rules::corner_list> = "expected the corner list in angle brackets, e.g. <A B C D>";
template <> inline constexpr const char* error_message<rules::corner_name> = "expected a corner name";
template <> inline constexpr const char* error_message<rules::close_angle> = "expected '>' closing the corner list (corner names are separated by spaces)";
template <> inline constexpr const char* error_message<rules::rule_body> = "expected '{' opening the rule's body";
template <> inline constexpr const char* error_message<rules::start_body> = "expected '{' opening the start shape";
template <> inline constexpr const char* error_message<rules::close_brace> = "expected '}'";
template <> inline constexpr const char* error_message<rules::close_rule> = "expected '}' closing the rule's body";
template <> inline constexpr const char* error_message<rules::construction> = "expected a node construction: edge(A, B, w), centroid(A, B, ...), mid(A, B), point(x, y, z) or a node's name";
template <> inline constexpr const char* error_message<rules::node_argument> = "expected a node's name";
template <> inline constexpr const char* error_message<rules::kw_rule> = "expected 'rule' after 'default', e.g. 'default rule Q <A B C D> { ... }'";
template <> inline constexpr const char* error_message<rules::condition> = "expected a condition after 'when': a guard is a condition, e.g. 'when area > 0.001 and generation < 6'";
template <> inline constexpr const char* error_message<rules::condition_atom> = "expected a condition, e.g. 'area > 0.001', 'random < 0.3' or 'not (generation >= 6)'";
template <> inline constexpr const char* error_message<rules::conjunction> = "expected a condition after 'or', e.g. 'area > 0.001'";
template <> inline constexpr const char* error_message<rules::material_name> = "expected the material's name in double quotes, e.g. material \"brass\"";
template <> inline constexpr const char* error_message<rules::close_material> = "expected '\"' closing the material's name (it must end on the same line)";
template <> inline constexpr const char* error_message<rules::label> = "expected where the face goes after '->': a rule's name, 'keep' or 'drop'";
template <> inline constexpr const char* error_message<rules::loop_variable> = "expected the loop's variable, e.g. 'for i { face P[i] P[i+1] c }'";
template <> inline constexpr const char* error_message<rules::loop_body> = "expected '{' opening the loop's body";
template <> inline constexpr const char* error_message<rules::close_loop> = "expected '}' closing the loop's body";
template <> inline constexpr const char* error_message<rules::face_corner> = "expected the face's corners: three or more node names";
template <> inline constexpr const char* error_message<rules::start_point> = "expected a point '(x, y, z)'";
template <> inline constexpr const char* error_message<rules::imported_rule> = "expected the name of a rule to import, e.g. 'import Q12 from \"lib/q12.rules\"'";
template <> inline constexpr const char* error_message<rules::from_clause> = "expected 'from' and the file to import from, e.g. 'import Q12 from \"lib/q12.rules\"' (rule names are separated by commas)";
template <> inline constexpr const char* error_message<rules::expect_target> = "expected 'rule NAME' or 'generation N' after 'expect'";
template <> inline constexpr const char* error_message<rules::expected_rule> = "expected the name of the rule whose expectations follow";
template <> inline constexpr const char* error_message<rules::expected_size> = "expected the number of corners of the face to apply the rule to, e.g. 'expect rule Fan <6> { ... }'";
template <> inline constexpr const char* error_message<rules::close_expected_size> = "expected '>' after the number of corners";
template <> inline constexpr const char* error_message<rules::expected_generation> = "expected a generation number";
template <> inline constexpr const char* error_message<rules::expect_body> = "expected '{' opening the expectations";
template <> inline constexpr const char* error_message<rules::count_unit> = "expected what is counted: faces, nodes, triangles, quads, pentagons, hexagons, heptagons, octagons or N-gons";
template <> inline constexpr const char* error_message<rules::close_expectations> = "expected a count such as '4 triangles' or '12 nodes', 'tiles', or '}' closing the expectations";

// Facades.
template <> inline constexpr const char* error_message<facade::item> = "expected 'param', 'columns', 'rows', 'mesh' or 'panel'";
template <> inline constexpr const char* error_message<facade::tracks> = "expected 'N of SIZE' or a list of sizes '(a, b, ...)'";
template <> inline constexpr const char* error_message<key<TAO_PEGTL_STRING("of")>> = "expected 'of' and the size, e.g. 'columns 22 of 3.048'";
template <> inline constexpr const char* error_message<facade::range_last> = "expected the last number of the range, e.g. 3..7";
template <> inline constexpr const char* error_message<facade::range_step> = "expected the step, e.g. 'every 2'";
template <> inline constexpr const char* error_message<facade::range> = "expected a number or a range, e.g. 3 or 3..7";
template <> inline constexpr const char* error_message<facade::selector> = "expected which panels: 'all', 'columns A..B', 'rows A..B', both, or 'faces A..B'";
template <> inline constexpr const char* error_message<facade::panel_property> = "expected 'use \"FILE\"', 'generation N', 'mirror x|y' or 'rotate 0|90|180|270'";
template <> inline constexpr const char* error_message<facade::mirror_axis> = "expected the axis to mirror: x or y";
template <> inline constexpr const char* error_message<facade::rotation> = "expected a rotation of 0, 90, 180 or 270 degrees";

}  // namespace anygeo::grammar
