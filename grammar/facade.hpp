// The grammar of facade files (.facade), as PEGTL rules (actions live in compiler/facade_parser.cpp,
// error messages in grammar/errors.hpp). A facade lays subdivision files out as panels, in the
// language of rule files:
//
//   param bay = 3.048
//   columns 22 of bay                 rows (lower, upper)
//   panel all use "../../rules/t2.rules" generation 4
//   panel columns 12..22 mirror x
//
// a grid of panels (column widths from the left, row heights from the bottom) or the faces of a
// `mesh "building.obj"`; panel statements, in order, set what covers the panels they select.
#pragma once

#include "grammar/file.hpp"
#include "grammar/rules.hpp"

namespace anygeo::grammar::facade {

struct kw_columns : key<TAO_PEGTL_STRING("columns")> {};
struct kw_rows : key<TAO_PEGTL_STRING("rows")> {};
struct kw_mesh : key<TAO_PEGTL_STRING("mesh")> {};
struct kw_panel : key<TAO_PEGTL_STRING("panel")> {};
// A rule file's items begin items here too, so that the facade compiler can refuse each, saying
// where it belongs.
struct top_keyword : sor<kw_param, kw_columns, kw_rows, kw_mesh, kw_panel, rules::kw_rule, rules::kw_import, rules::kw_expect, rules::kw_start> {};
// `columns` and `rows` are also the grid's size in expressions: statements and selections begin
// with them where no expression can stand.
struct keyword : sor<kw_param, kw_mesh, kw_panel> {};
struct name : name_but<keyword> {};

// The layout.
struct track_count : digits {};
struct repeated_tracks : if_must<track_count, _, key<TAO_PEGTL_STRING("of")>, _, expr<name>> {};
struct listed_tracks : if_must<one<'('>, _, expr<name>, star<_, comma, _, expr<name>>, _, close_paren> {};
struct tracks : sor<repeated_tracks, listed_tracks> {};
struct columns_decl : if_must<kw_columns, _, tracks> {};
struct rows_decl : if_must<kw_rows, _, tracks> {};
struct mesh_decl : if_must<kw_mesh, _, import_path> {};

// Panels.
struct range_first : digits {};
struct range_last : digits {};
struct range_step : digits {};
struct range : seq<range_first, opt<_, two<'.'>, _, must<range_last>>, opt<_, key<TAO_PEGTL_STRING("every")>, _, must<range_step>>> {};
struct select_all : key<TAO_PEGTL_STRING("all")> {};
struct select_columns : if_must<key<TAO_PEGTL_STRING("columns")>, _, range> {};
struct select_rows : if_must<key<TAO_PEGTL_STRING("rows")>, _, range> {};
struct select_faces : if_must<key<TAO_PEGTL_STRING("faces")>, _, range> {};
struct selector : sor<select_all, seq<select_columns, opt<_, select_rows>>, select_rows, select_faces> {};
struct use_clause : if_must<key<TAO_PEGTL_STRING("use")>, _, import_path, opt<_, import_arguments<name>>> {};
struct generation_clause : if_must<key<TAO_PEGTL_STRING("generation")>, _, expr<name>> {};
struct mirror_axis : one<'x', 'y'> {};
struct mirror_clause : if_must<key<TAO_PEGTL_STRING("mirror")>, _, mirror_axis, not_at<identifier_other>> {};
struct rotation : sor<TAO_PEGTL_STRING("270"), TAO_PEGTL_STRING("180"), TAO_PEGTL_STRING("90"), one<'0'>> {};
struct rotate_clause : if_must<key<TAO_PEGTL_STRING("rotate")>, _, rotation, not_at<identifier_other>> {};
struct panel_property : sor<use_clause, generation_clause, mirror_clause, rotate_clause> {};
struct panel_decl : if_must<kw_panel, _, selector, _, panel_property, star<_, panel_property>> {};

// A rule file's item: a rule is placed at its name (or where its name would be), the others at
// their keyword; what follows is skipped to the next item.
struct misplaced_rule_name : opt<identifier> {};
struct misplaced_rule : seq<rules::kw_rule, _, misplaced_rule_name> {};
struct misplaced_item : seq<sor<misplaced_rule, rules::kw_import, rules::kw_expect, rules::kw_start>, opt<skip_item<top_keyword>>> {};

struct item : sor<param_decl<name>, columns_decl, rows_decl, mesh_decl, panel_decl, misplaced_item> {};
struct file : grammar::file<item, top_keyword> {};

}  // namespace anygeo::grammar::facade
