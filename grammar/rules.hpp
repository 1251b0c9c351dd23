// The grammar of rule files (.rules), as PEGTL rules (actions live in compiler/parser.cpp, error
// messages in grammar/errors.hpp). A file is a list of top-level items:
//
//   param w1 = 0.66
//   import T9, P2 from "lib/t9_p2.rules" (w1 = 0.5)
//   start { face (-0.5, -0.5, 0) (0.5, -0.5, 0) (0.5, 0.5, 0) (-0.5, 0.5, 0) }
//   rule Q12 <A B C D> { let s = length_xy(A) / 10  node ab1 = edge(A, B, w1) + s ...  face A ab1 da2 }
//   default rule Q <A B C D> when area > 0.001 and not (generation >= 6) { ... face A B c -> Frame material "brass" }
//   rule Fan <P...> { node c = centroid(P...)  for i { face P[i] P[i+1] c } }
//   expect rule Q12 { 4 triangles, 1 octagon, 12 nodes, tiles }
//   expect rule Fan <6> { 6 triangles }
//   expect generation 1 { 4 triangles, 1 octagon, 16 nodes }
//
// Statements begin with a keyword, so no separators are needed; a syntax error skips to the next
// statement (inside a rule) or the next top-level item.
#pragma once

#include "grammar/file.hpp"

namespace anygeo::grammar::rules {

struct kw_start : key<TAO_PEGTL_STRING("start")> {};
struct kw_rule : key<TAO_PEGTL_STRING("rule")> {};
struct kw_let : key<TAO_PEGTL_STRING("let")> {};
struct kw_node : key<TAO_PEGTL_STRING("node")> {};
struct kw_aux : key<TAO_PEGTL_STRING("aux")> {};
struct kw_face : key<TAO_PEGTL_STRING("face")> {};
struct kw_import : key<TAO_PEGTL_STRING("import")> {};
struct kw_from : key<TAO_PEGTL_STRING("from")> {};
struct kw_expect : key<TAO_PEGTL_STRING("expect")> {};
struct kw_generation : key<TAO_PEGTL_STRING("generation")> {};
struct kw_tiles : key<TAO_PEGTL_STRING("tiles")> {};
struct kw_default : key<TAO_PEGTL_STRING("default")> {};
struct kw_when : key<TAO_PEGTL_STRING("when")> {};
struct kw_and : key<TAO_PEGTL_STRING("and")> {};
struct kw_or : key<TAO_PEGTL_STRING("or")> {};
struct kw_not : key<TAO_PEGTL_STRING("not")> {};
struct kw_material : key<TAO_PEGTL_STRING("material")> {};
struct top_keyword : sor<kw_param, kw_start, kw_default, kw_rule, kw_import, kw_expect> {};
struct keyword : sor<top_keyword, kw_let, kw_node, kw_aux, kw_face, kw_from, kw_when, kw_and, kw_or, kw_not, kw_material> {};
struct name : name_but<keyword> {};

// What names a node where one is expected: `A`, and in `<P...>` rules (grammar/polygons.hpp) also
// an element `P[i + 1]` or all of an array spread, `P...`.
struct reference_name : name {};
struct spread : TAO_PEGTL_STRING("...") {};
struct node_reference : seq<reference_name, opt<sor<element_index<name>, spread>>> {};

// Node constructions.
struct node_argument : node_reference {};
struct edge_call : if_must<seq<key<TAO_PEGTL_STRING("edge")>, _, one<'('>>, _, node_argument, _, comma, _, node_argument, _, comma, _, expr<name>, _, close_paren> {};
struct centroid_call : if_must<seq<key<TAO_PEGTL_STRING("centroid")>, _, one<'('>>, _, node_argument, star<_, comma, _, node_argument>, _, close_paren> {};
struct mid_call : if_must<seq<key<TAO_PEGTL_STRING("mid")>, _, one<'('>>, _, node_argument, _, comma, _, node_argument, _, close_paren> {};
struct point_call : if_must<seq<key<TAO_PEGTL_STRING("point")>, _, one<'('>>, _, expr<name>, _, comma, _, expr<name>, _, comma, _, expr<name>, _, close_paren> {};
struct copy_of : node_reference {};
struct construction : sor<edge_call, centroid_call, mid_call, point_call, copy_of> {};
struct shift : if_must<seq<_, one<'+'>>, _, expr<name>> {};

// Statements inside a rule.
// `let d[i] = ...` and `node e[i] = ...` inside a loop declare one element per iteration.
struct declared_index : element_index<name> {};
struct let_decl : if_must<kw_let, _, declared_name<name>, opt<declared_index>, _, equals, _, expr<name>> {};
struct node_decl : if_must<sor<kw_node, kw_aux>, _, declared_name<name>, opt<declared_index>, _, equals, _, construction, opt<shift>> {};
// A face's corners end where the next statement begins. `let`, `node`, `aux` and `face` are
// keywords, which no corner is; `for` is a keyword only where a statement begins, so a corner is
// no `for` that a loop's variable and its `{` follow (a node named `for` is still a corner).
struct kw_for : key<TAO_PEGTL_STRING("for")> {};
struct loop_start : seq<kw_for, _, name, _, one<'{'>> {};
struct face_corner : seq<not_at<loop_start>, node_reference> {};
// What follows the corners, in either order: `material "NAME"` (the child's and its descendants'),
// `-> LABEL` (the rule the child goes to, or `keep`: it stays as it is for good, or `drop`: it is
// never made). `keep` and `drop` are words only there, not keywords.
struct material_text : star<not_one<'"', '\n', '\r'>> {};
struct close_material : one<'"'> {};
struct material_name : if_must<one<'"'>, material_text, close_material> {};
struct material_clause : if_must<kw_material, _, material_name> {};
struct kw_keep : key<TAO_PEGTL_STRING("keep")> {};
struct kw_drop : key<TAO_PEGTL_STRING("drop")> {};
struct label_rule : name {};
struct label : sor<kw_keep, kw_drop, label_rule> {};
struct target_clause : if_must<TAO_PEGTL_STRING("->"), _, label> {};
struct face_suffix : sor<material_clause, target_clause> {};
struct face_decl : if_must<kw_face, _, face_corner, star<_, face_corner>, star<_, face_suffix>> {};
struct statement;
struct skip_statement : sor<seq<plus<not_one<'\n', '}'>>, opt<eol>>, eol> {};
struct statement_or_skip : sor<try_catch<must<statement>>, skip_statement> {};
struct close_brace : one<'}'> {};
struct open_brace : one<'{'> {};
struct statements : star<not_at<close_brace>, not_at<top_keyword>, not_at<eof>, statement_or_skip, _> {};
// `for i { ... }`: its statements once for each corner of a `<P...>` rule, i = 0 .. n-1. `for` is
// a keyword only where a statement begins, so older files' names `for` still mean what they meant.
struct loop_variable : name {};
struct close_loop : one<'}'> {};
struct loop_body : if_must<open_brace, _, statements, close_loop> {};
struct for_statement : if_must<kw_for, _, loop_variable, _, loop_body> {};
struct statement : sor<let_decl, node_decl, face_decl, for_statement> {};
struct close_rule : one<'}'> {};
struct rule_body : if_must<open_brace, _, statements, close_rule> {};

// Guards: comparisons of scalar expressions joined by `and` (which binds tighter), `or` and `not`,
// with parentheses. A bare expression parses too, so that the checker can say at its place that
// it is no condition.
struct compare_op : sor<TAO_PEGTL_STRING("<="), TAO_PEGTL_STRING(">="), TAO_PEGTL_STRING("=="), TAO_PEGTL_STRING("!="), one<'<'>, one<'>'>> {};
struct condition;
struct condition_atom;
struct comparison_tail : if_must<seq<_, compare_op>, _, expr<name>> {};
struct comparison : seq<expr<name>, opt<comparison_tail>> {};
// `(` opens a condition or an expression: `(a < b) or c` against `(a + b) * 2 < c`. The condition
// is tried first and taken only when no operator of an expression or a comparison follows it; the
// parser's control undoes what a failed try built.
struct condition_paren : seq<one<'('>, _, condition, _, one<')'>, not_at<_, sor<mul_op, add_op, compare_op>>> {};
struct negated : if_must<kw_not, _, condition_atom> {};
struct condition_atom : sor<negated, condition_paren, comparison> {};
struct conjunction_tail : if_must<seq<_, kw_and>, _, condition_atom> {};
struct conjunction : seq<condition_atom, star<conjunction_tail>> {};
struct disjunction_tail : if_must<seq<_, kw_or>, _, conjunction> {};
struct condition : seq<conjunction, star<disjunction_tail>> {};
struct guard : if_must<kw_when, _, condition> {};

// Top-level items.
struct rule_name : name {};
struct corner_name : name {};
struct open_angle : one<'<'> {};
struct close_angle : one<'>'> {};
// `<A B C D>` names each corner of a rule for one size; `<P...>` binds every corner of any polygon.
struct any_polygon : spread {};
struct corner_list : if_must<open_angle, _, corner_name, sor<any_polygon, star<_, corner_name>>, _, close_angle> {};
struct default_marker : if_must<kw_default, _, kw_rule> {};
struct rule_keyword : sor<default_marker, kw_rule> {};
struct rule_decl : if_must<rule_keyword, _, rule_name, _, corner_list, _, opt<guard, _>, rule_body> {};
struct start_point : if_must<open_paren, _, expr<name>, _, comma, _, expr<name>, _, comma, _, expr<name>, _, close_paren> {};
struct start_face : if_must<kw_face, _, start_point, star<_, start_point>> {};
struct start_body : if_must<open_brace, _, star<start_face, _>, close_brace> {};
struct start_decl : if_must<kw_start, _, start_body> {};

// Imports: rules taken from another file, its parameters set for this use.
struct imported_rule : name {};
struct from_clause : kw_from {};
struct import_decl : if_must<kw_import, _, imported_rule, star<_, one<','>, _, imported_rule>, _, from_clause, _, import_path, opt<_, import_arguments<name>>> {};

// Expectations, verified by `anygeo-run FILE --check`: "4 triangles", "9-gons 2", "12 nodes", "tiles".
struct count_value : digits {};
struct count_unit : sor<seq<digits, one<'-'>, TAO_PEGTL_STRING("gon"), opt<one<'s'>>, not_at<identifier_other>>, identifier> {};
struct expected_count : if_must<count_value, _, count_unit> {};
struct expected_tiling : kw_tiles {};
struct expected_item : sor<expected_count, expected_tiling> {};
struct close_expectations : one<'}'> {};
struct expect_body : if_must<open_brace, _, star<expected_item, _, opt<comma, _>>, close_expectations> {};
struct expected_rule : name {};
struct expected_size : digits {};
struct close_expected_size : one<'>'> {};
struct expect_size : if_must<open_angle, _, expected_size, _, close_expected_size> {};
struct expected_generation : digits {};
struct expect_rule : if_must<kw_rule, _, expected_rule, opt<_, expect_size>> {};
struct expect_generation : if_must<kw_generation, _, expected_generation> {};
struct expect_target : sor<expect_rule, expect_generation> {};
struct expect_decl : if_must<kw_expect, _, expect_target, _, expect_body> {};

// A facade's statement is an error that says which kind of file it belongs in; the words are
// keywords of facades only, free as names here.
struct facade_keyword : sor<key<TAO_PEGTL_STRING("columns")>, key<TAO_PEGTL_STRING("rows")>, key<TAO_PEGTL_STRING("mesh")>, key<TAO_PEGTL_STRING("panel")>> {};
struct facade_statement : seq<at<facade_keyword>, tao::pegtl::raise<facade_statement>> {};

struct item : sor<param_decl<name>, start_decl, rule_decl, import_decl, expect_decl, facade_statement> {};
struct file : grammar::file<item, top_keyword> {};

}  // namespace anygeo::grammar::rules
