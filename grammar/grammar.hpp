// The grammar of anygeo rule files, as PEGTL rules (actions live in compiler/parser.cpp,
// error messages in grammar/errors.hpp). A file is a list of top-level items:
//
//   param w1 = 0.66
//   import T9, P2 from "lib/t9_p2.rules" (w1 = 0.5)
//   start { face (-0.5, -0.5, 0) (0.5, -0.5, 0) (0.5, 0.5, 0) (-0.5, 0.5, 0) }
//   rule Q12 <A B C D> { let s = length_xy(A) / 10  node ab1 = edge(A, B, w1) + s ...  face A ab1 da2 }
//   expect rule Q12 { 4 triangles, 1 octagon, 12 nodes, tiles }
//   expect generation 1 { 4 triangles, 1 octagon, 16 nodes }
//
// A facade file (.facade) lays subdivision files out as panels, in the same language:
//   columns 22 of bay                 rows (lower, upper)
//   panel all use "../../rules/t2.rules" generation 4
//   panel columns 12..22 mirror x
//
// Statements begin with a keyword, so no separators are needed; a syntax error skips to the next
// statement (inside a rule) or the next top-level item, so that one run reports every error.
#pragma once

#include <tao/pegtl.hpp>

namespace anygeo::grammar {

using namespace tao::pegtl;

// Lexical: blanks and comments (# or //, to the end of the line).
struct line_comment : seq<sor<one<'#'>, two<'/'>>, until<eolf>> {};
struct blank : sor<space, line_comment> {};
struct _ : star<blank> {};

template <typename Word> struct key : seq<Word, not_at<identifier_other>> {};
struct kw_param : key<TAO_PEGTL_STRING("param")> {};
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
struct kw_columns : key<TAO_PEGTL_STRING("columns")> {};
struct kw_rows : key<TAO_PEGTL_STRING("rows")> {};
struct kw_mesh : key<TAO_PEGTL_STRING("mesh")> {};
struct kw_panel : key<TAO_PEGTL_STRING("panel")> {};
struct top_keyword : sor<kw_param, kw_start, kw_rule, kw_import, kw_expect, kw_columns, kw_rows, kw_mesh, kw_panel> {};
struct keyword : sor<top_keyword, kw_let, kw_node, kw_aux, kw_face, kw_from> {};
struct name : seq<not_at<keyword>, identifier> {};

// Numbers: 0.66, .33, 10, 1e-3, and the seed's Java spelling .66f.
struct digits : plus<digit> {};
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, digits> {};
struct number : seq<sor<seq<digits, opt<one<'.'>, star<digit>>>, seq<one<'.'>, digits>>, opt<exponent>, opt<one<'f', 'F'>>, not_at<identifier_other>> {};

// Scalar expressions, float32, evaluated left to right as written.
struct expr;
struct unary;
struct open_paren : one<'('> {};
struct close_paren : one<')'> {};
struct paren : if_must<one<'('>, _, expr, _, close_paren> {};
struct component_letter : one<'x', 'y', 'z'> {};
struct component : seq<name, one<'.'>, must<component_letter>> {};
struct call_open : seq<name, _, one<'('>> {};
struct call_args : opt<expr, star<_, one<','>, _, expr>> {};
struct function_call : if_must<call_open, _, call_args, _, close_paren> {};
struct number_literal : number {};
struct name_reference : name {};
struct primary : sor<number_literal, paren, function_call, component, name_reference> {};
struct negation : if_must<one<'-'>, _, unary> {};
struct unary : sor<negation, primary> {};
struct mul_op : one<'*', '/'> {};
struct add_op : one<'+', '-'> {};
struct product_tail : if_must<seq<_, mul_op>, _, unary> {};
struct product : seq<unary, star<product_tail>> {};
struct sum_tail : if_must<seq<_, add_op>, _, product> {};
struct expr : seq<product, star<sum_tail>> {};

// Node constructions.
struct node_argument : name {};
struct comma : one<','> {};
struct edge_call : if_must<seq<key<TAO_PEGTL_STRING("edge")>, _, one<'('>>, _, node_argument, _, comma, _, node_argument, _, comma, _, expr, _, close_paren> {};
struct centroid_call : if_must<seq<key<TAO_PEGTL_STRING("centroid")>, _, one<'('>>, _, node_argument, star<_, comma, _, node_argument>, _, close_paren> {};
struct mid_call : if_must<seq<key<TAO_PEGTL_STRING("mid")>, _, one<'('>>, _, node_argument, _, comma, _, node_argument, _, close_paren> {};
struct point_call : if_must<seq<key<TAO_PEGTL_STRING("point")>, _, one<'('>>, _, expr, _, comma, _, expr, _, comma, _, expr, _, close_paren> {};
struct copy_of : name {};
struct construction : sor<edge_call, centroid_call, mid_call, point_call, copy_of> {};
struct shift : if_must<seq<_, one<'+'>>, _, expr> {};

// Statements inside a rule.
struct declared_name : name {};
struct equals : one<'='> {};
struct let_decl : if_must<kw_let, _, declared_name, _, equals, _, expr> {};
struct node_decl : if_must<sor<kw_node, kw_aux>, _, declared_name, _, equals, _, construction, opt<shift>> {};
struct face_corner : name {};
struct face_decl : if_must<kw_face, _, face_corner, star<_, face_corner>> {};
struct statement : sor<let_decl, node_decl, face_decl> {};
struct skip_statement : sor<seq<plus<not_one<'\n', '}'>>, opt<eol>>, eol> {};
struct statement_or_skip : sor<try_catch<must<statement>>, skip_statement> {};
struct close_brace : one<'}'> {};
struct open_brace : one<'{'> {};
struct close_rule : one<'}'> {};
struct rule_body : if_must<open_brace, _, star<not_at<close_brace>, not_at<top_keyword>, not_at<eof>, statement_or_skip, _>, close_rule> {};

// Top-level items.
struct rule_name : name {};
struct corner_name : name {};
struct open_angle : one<'<'> {};
struct close_angle : one<'>'> {};
struct corner_list : if_must<open_angle, _, corner_name, star<_, corner_name>, _, close_angle> {};
struct rule_decl : if_must<kw_rule, _, rule_name, _, corner_list, _, rule_body> {};
struct param_decl : if_must<kw_param, _, declared_name, _, equals, _, expr> {};
struct start_point : if_must<open_paren, _, expr, _, comma, _, expr, _, comma, _, expr, _, close_paren> {};
struct start_face : if_must<kw_face, _, start_point, star<_, start_point>> {};
struct start_body : if_must<open_brace, _, star<start_face, _>, close_brace> {};
struct start_decl : if_must<kw_start, _, start_body> {};

// Imports: rules taken from another file, its parameters set for this use. The path is relative
// to the importing file.
struct imported_rule : name {};
struct from_clause : kw_from {};
struct path_text : star<not_one<'"', '\n', '\r'>> {};
struct close_quote : one<'"'> {};
struct import_path : if_must<one<'"'>, path_text, close_quote> {};
struct argument_name : name {};
struct import_argument : if_must<argument_name, _, equals, _, expr> {};
struct import_arguments : if_must<one<'('>, _, opt<import_argument, star<_, comma, _, import_argument>>, _, close_paren> {};
struct import_decl : if_must<kw_import, _, imported_rule, star<_, one<','>, _, imported_rule>, _, from_clause, _, import_path, opt<_, import_arguments>> {};

// Expectations, verified by `anygeo-run FILE --check`: "4 triangles", "9-gons 2", "12 nodes", "tiles".
struct count_value : digits {};
struct count_unit : sor<seq<digits, one<'-'>, TAO_PEGTL_STRING("gon"), opt<one<'s'>>, not_at<identifier_other>>, identifier> {};
struct expected_count : if_must<count_value, _, count_unit> {};
struct expected_tiling : kw_tiles {};
struct expected_item : sor<expected_count, expected_tiling> {};
struct close_expectations : one<'}'> {};
struct expect_body : if_must<open_brace, _, star<expected_item, _, opt<comma, _>>, close_expectations> {};
struct expected_rule : name {};
struct expected_generation : digits {};
struct expect_rule : if_must<kw_rule, _, expected_rule> {};
struct expect_generation : if_must<kw_generation, _, expected_generation> {};
struct expect_target : sor<expect_rule, expect_generation> {};
struct expect_decl : if_must<kw_expect, _, expect_target, _, expect_body> {};

// Facades: a grid of panels (column widths from the left, row heights from the bottom) or the faces
// of a mesh; panel statements, in order, set what covers the panels they select.
struct track_count : digits {};
struct repeated_tracks : if_must<track_count, _, key<TAO_PEGTL_STRING("of")>, _, expr> {};
struct listed_tracks : if_must<one<'('>, _, expr, star<_, comma, _, expr>, _, close_paren> {};
struct tracks : sor<repeated_tracks, listed_tracks> {};
struct columns_decl : if_must<kw_columns, _, tracks> {};
struct rows_decl : if_must<kw_rows, _, tracks> {};
struct mesh_decl : if_must<kw_mesh, _, import_path> {};
struct range_first : digits {};
struct range_last : digits {};
struct range_step : digits {};
struct range : seq<range_first, opt<_, two<'.'>, _, must<range_last>>, opt<_, key<TAO_PEGTL_STRING("every")>, _, must<range_step>>> {};
struct select_all : key<TAO_PEGTL_STRING("all")> {};
struct select_columns : if_must<kw_columns, _, range> {};
struct select_rows : if_must<kw_rows, _, range> {};
struct select_faces : if_must<key<TAO_PEGTL_STRING("faces")>, _, range> {};
struct selector : sor<select_all, seq<select_columns, opt<_, select_rows>>, select_rows, select_faces> {};
struct use_clause : if_must<key<TAO_PEGTL_STRING("use")>, _, import_path, opt<_, import_arguments>> {};
struct generation_clause : if_must<kw_generation, _, expr> {};
struct mirror_axis : one<'x', 'y'> {};
struct mirror_clause : if_must<key<TAO_PEGTL_STRING("mirror")>, _, mirror_axis, not_at<identifier_other>> {};
struct rotation : sor<TAO_PEGTL_STRING("270"), TAO_PEGTL_STRING("180"), TAO_PEGTL_STRING("90"), one<'0'>> {};
struct rotate_clause : if_must<key<TAO_PEGTL_STRING("rotate")>, _, rotation, not_at<identifier_other>> {};
struct panel_property : sor<use_clause, generation_clause, mirror_clause, rotate_clause> {};
struct panel_decl : if_must<kw_panel, _, selector, _, panel_property, star<_, panel_property>> {};

struct item : sor<param_decl, start_decl, rule_decl, import_decl, expect_decl, columns_decl, rows_decl, mesh_decl, panel_decl> {};
struct skip_line : sor<seq<plus<not_one<'\n'>>, opt<eol>>, eol> {};
struct skip_item : seq<skip_line, star<not_at<_, top_keyword>, skip_line>> {};
struct item_or_skip : sor<try_catch<must<item>>, skip_item> {};
struct file : seq<_, star<not_at<eof>, item_or_skip, _>, eof> {};

}  // namespace anygeo::grammar
