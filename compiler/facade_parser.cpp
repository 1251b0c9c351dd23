#include "compiler/parser.hpp"

#include "compiler/parse_actions.hpp"
#include "program/parse_number.hpp"

namespace anygeo {
namespace {

namespace f = grammar::facade;
using parsing::position_of;

// The pieces of the layout statement or panel statement being parsed.
struct FacadeState : parsing::ParseState {
  explicit FacadeState(Diagnostics& d, ast::Facade& f) : ParseState(d, f.params), facade(f) {}
  ast::Facade& facade;

  ast::Tracks tracks;
  ast::Panel panel;
  ast::Range range;
};

template <typename Rule>
struct action : parsing::action<Rule> {};

template <>
struct action<f::track_count> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.tracks.count = in.string();
  }
};

template <typename Rule>
struct collects_tracks {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    st.tracks.pos = st.statement_pos;
    st.tracks.sizes = st.pop_exprs(st.exprs.size());
    auto& target = std::is_same_v<Rule, f::columns_decl> ? st.facade.columns : st.facade.rows;
    if (target)
      st.diagnostics.error(st.statement_pos,
                           fmt::format("the {} are already given at line {}",
                                       std::is_same_v<Rule, f::columns_decl> ? "columns" : "rows", target->pos.line));
    else
      target = std::move(st.tracks);
    st.tracks = ast::Tracks{};
  }
};
template <>
struct action<f::kw_columns> : parsing::begins_statement {};
template <>
struct action<f::kw_rows> : parsing::begins_statement {};
template <>
struct action<f::columns_decl> : collects_tracks<f::columns_decl> {};
template <>
struct action<f::rows_decl> : collects_tracks<f::rows_decl> {};

template <>
struct action<f::kw_mesh> : parsing::begins_naming_a_file {};
template <>
struct action<f::mesh_decl> {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    if (st.facade.mesh)
      st.diagnostics.error(st.statement_pos,
                           fmt::format("the mesh is already given at line {}", st.facade.mesh->pos.line));
    else
      st.facade.mesh = std::move(st.import);
  }
};

template <>
struct action<f::kw_panel> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.begin_statement(position_of(in));
    st.panel = ast::Panel{};
    st.panel.pos = position_of(in);
    st.import = ast::Import{};
  }
};
template <>
struct action<f::range_first> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.range = ast::Range{position_of(in), in.string(), {}, {}};
  }
};
template <>
struct action<f::range_last> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.range.last = in.string();
  }
};
template <>
struct action<f::range_step> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.range.step = in.string();
  }
};
template <>
struct action<f::select_all> {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    st.panel.all = true;
  }
};
template <>
struct action<f::select_columns> {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    st.panel.columns = st.range;
  }
};
template <>
struct action<f::select_rows> {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    st.panel.rows = st.range;
  }
};
template <>
struct action<f::select_faces> {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    st.panel.faces = st.range;
  }
};
template <>
struct action<f::use_clause> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.import.pos = position_of(in);
    st.panel.use = std::move(st.import);
    st.import = ast::Import{};
  }
};
template <>
struct action<f::generation_clause> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.panel.generation = st.pop_expr();
    st.panel.generation_pos = position_of(in);
  }
};
template <>
struct action<f::mirror_axis> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.panel.mirror = in.peek_char();
  }
};
template <>
struct action<f::rotation> {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.panel.rotate = parse_number<int>(in.string());
  }
};
template <>
struct action<f::panel_decl> {
  template <typename Input>
  static void apply(const Input&, FacadeState& st) {
    st.facade.panels.push_back(std::move(st.panel));
    st.panel = ast::Panel{};
  }
};

template <const char* What>
struct misplaces {
  template <typename Input>
  static void apply(const Input& in, FacadeState& st) {
    st.facade.misplaced.push_back({position_of(in), What});
  }
};
inline constexpr char kRules[] = "rules", kImports[] = "imports", kExpectations[] = "expectations",
                      kStartShapes[] = "start shapes";
template <>
struct action<f::misplaced_rule_name> : misplaces<kRules> {};
template <>
struct action<grammar::rules::kw_import> : misplaces<kImports> {};
template <>
struct action<grammar::rules::kw_expect> : misplaces<kExpectations> {};
template <>
struct action<grammar::rules::kw_start> : misplaces<kStartShapes> {};

}  // namespace

ast::Facade parse_facade(const Source& source, Diagnostics& diagnostics) {
  ast::Facade facade;
  FacadeState state{diagnostics, facade};
  parsing::parse_file<f::file, action>(source, state);
  return facade;
}

}  // namespace anygeo
