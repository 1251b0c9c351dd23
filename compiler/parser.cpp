#include "compiler/parser.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>

#include "grammar/errors.hpp"
#include "grammar/grammar.hpp"

namespace anygeo {
namespace {

namespace pegtl = tao::pegtl;
namespace g = grammar;

template <typename Input>
SourcePos position_of(const Input& in) {
  const auto p = in.position();
  return SourcePos{p.byte, p.line, p.column};
}

// Operand stacks for the expression under construction, and the pieces of the statement or item
// being parsed; the keyword that begins a statement clears them, so a statement abandoned by
// error recovery leaves nothing behind.
struct ParseState {
  ParseState(Diagnostics& d, ast::Module& m) : diagnostics(d), module(m) {}
  Diagnostics& diagnostics;
  ast::Module& module;
  int depth = 0;
  bool in_panel = false;

  std::vector<ast::ExprPtr> exprs;
  std::vector<std::pair<char, SourcePos>> operators;
  struct PendingCall {
    std::size_t first_argument;
    std::string function;
    SourcePos pos;
  };
  std::vector<PendingCall> calls;
  std::vector<ast::Name> names;

  SourcePos statement_pos;
  bool auxiliary = false;
  ast::Name declared;
  ast::Construction construction;
  bool has_shift = false;
  ast::Rule rule;
  std::vector<std::array<ast::ExprPtr, 3>> points;
  std::vector<ast::StartFace> start_faces;
  ast::Import import;
  ast::Name argument;
  ast::Expectation expectation;
  ast::ExpectedCount count;
  ast::Tracks tracks;
  ast::Panel panel;
  ast::Range range;

  void begin_statement(SourcePos pos) {
    exprs.clear();
    operators.clear();
    calls.clear();
    names.clear();
    points.clear();
    has_shift = false;
    in_panel = false;
    statement_pos = pos;
  }
  ast::ExprPtr pop_expr() {
    ast::ExprPtr e = std::move(exprs.back());
    exprs.pop_back();
    return e;
  }
  std::vector<ast::ExprPtr> pop_exprs(std::size_t count) {
    std::vector<ast::ExprPtr> out;
    for (std::size_t i = exprs.size() - count; i < exprs.size(); ++i) out.push_back(std::move(exprs[i]));
    exprs.resize(exprs.size() - count);
    return out;
  }
};

ast::ExprPtr make_expr(ast::Expr::Kind kind, SourcePos pos) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = kind;
  e->pos = pos;
  return e;
}

template <typename Rule>
struct control : pegtl::normal<Rule> {
  template <typename Input, typename... States>
  static void start(const Input& in, ParseState& st) {
    if constexpr (std::is_same_v<Rule, g::unary>) {
      if (++st.depth > kMaxExpressionDepth) {
        --st.depth;
        raise_message(in, st, fmt::format("expression nested too deeply (the limit is {} levels)", kMaxExpressionDepth));
      }
    }
  }
  template <typename Input>
  static void success(const Input&, ParseState& st) {
    if constexpr (std::is_same_v<Rule, g::unary>) --st.depth;
  }
  template <typename Input>
  static void failure(const Input&, ParseState& st) {
    if constexpr (std::is_same_v<Rule, g::unary>) --st.depth;
  }
  template <typename Input>
  [[noreturn]] static void raise(const Input& in, ParseState& st) {
    raise_message(in, st, g::error_message<Rule>);
  }
  template <typename Input>
  [[noreturn]] static void raise_message(const Input& in, ParseState& st, const std::string& message) {
    st.diagnostics.error(position_of(in), message);
    throw pegtl::parse_error(message, in);
  }
};

template <typename Rule>
struct action : pegtl::nothing<Rule> {};

template <typename Keyword>
struct begins_statement {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.begin_statement(position_of(in));
    st.auxiliary = std::is_same_v<Keyword, g::kw_aux>;
  }
};
template <> struct action<g::kw_let> : begins_statement<g::kw_let> {};
template <> struct action<g::kw_node> : begins_statement<g::kw_node> {};
template <> struct action<g::kw_aux> : begins_statement<g::kw_aux> {};
template <> struct action<g::kw_face> : begins_statement<g::kw_face> {};
template <> struct action<g::kw_param> : begins_statement<g::kw_param> {};
template <> struct action<g::kw_start> : begins_statement<g::kw_start> {};

template <> struct action<g::kw_rule> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.begin_statement(position_of(in));
    st.rule = ast::Rule{};
  }
};

template <> struct action<g::number_literal> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::number, position_of(in));
    e->text = in.string();
    errno = 0;
    e->number = std::strtof(e->text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(e->number))
      st.diagnostics.error(e->pos, fmt::format("number '{}' is too large for float32 (at most about 3.4e38)", e->text));
    st.exprs.push_back(std::move(e));
  }
};

template <> struct action<g::name_reference> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::name, position_of(in));
    e->text = in.string();
    st.exprs.push_back(std::move(e));
  }
};

template <> struct action<g::component> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::component, position_of(in));
    const std::string text = in.string();
    e->text = text.substr(0, text.size() - 2);
    e->op = text.back();
    st.exprs.push_back(std::move(e));
  }
};

template <> struct action<g::call_open> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    std::string text = in.string();
    std::size_t end = 0;
    while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
    st.calls.push_back({st.exprs.size(), text.substr(0, end), position_of(in)});
  }
};

template <> struct action<g::function_call> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    ParseState::PendingCall call = std::move(st.calls.back());
    st.calls.pop_back();
    auto e = make_expr(ast::Expr::Kind::call, call.pos);
    e->text = std::move(call.function);
    e->operands = st.pop_exprs(st.exprs.size() - call.first_argument);
    st.exprs.push_back(std::move(e));
  }
};

template <> struct action<g::negation> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::negate, position_of(in));
    e->operands.push_back(st.pop_expr());
    st.exprs.push_back(std::move(e));
  }
};

template <typename Rule>
struct pushes_operator {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.operators.emplace_back(in.peek_char(), position_of(in));
  }
};
template <> struct action<g::mul_op> : pushes_operator<g::mul_op> {};
template <> struct action<g::add_op> : pushes_operator<g::add_op> {};

template <typename Rule>
struct folds_binary {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    auto [op, pos] = st.operators.back();
    st.operators.pop_back();
    auto e = make_expr(ast::Expr::Kind::binary, pos);
    e->op = op;
    e->operands = st.pop_exprs(2);
    st.exprs.push_back(std::move(e));
  }
};
template <> struct action<g::product_tail> : folds_binary<g::product_tail> {};
template <> struct action<g::sum_tail> : folds_binary<g::sum_tail> {};

template <typename Input>
ast::Name name_of(const Input& in) {
  return ast::Name{in.string(), position_of(in)};
}

template <> struct action<g::declared_name> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.declared = name_of(in);
  }
};

template <typename Rule>
struct collects_name {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.names.push_back(name_of(in));
  }
};
template <> struct action<g::node_argument> : collects_name<g::node_argument> {};
template <> struct action<g::face_corner> : collects_name<g::face_corner> {};

template <ast::Construction::Kind Kind, std::size_t ScalarCount>
struct builds_construction {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.construction = ast::Construction{Kind, position_of(in), std::move(st.names), st.pop_exprs(ScalarCount)};
    st.names.clear();
  }
};
template <> struct action<g::edge_call> : builds_construction<ast::Construction::Kind::edge, 1> {};
template <> struct action<g::centroid_call> : builds_construction<ast::Construction::Kind::centroid, 0> {};
template <> struct action<g::mid_call> : builds_construction<ast::Construction::Kind::mid, 0> {};
template <> struct action<g::point_call> : builds_construction<ast::Construction::Kind::point, 3> {};
template <> struct action<g::copy_of> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.construction = ast::Construction{ast::Construction::Kind::copy, position_of(in), {name_of(in)}, {}};
  }
};

template <> struct action<g::shift> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.has_shift = true;
  }
};

template <> struct action<g::let_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.rule.body.emplace_back(ast::LetDecl{st.declared, st.pop_expr()});
  }
};

template <> struct action<g::node_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    ast::NodeDecl node{st.auxiliary, st.declared, std::move(st.construction), nullptr};
    if (st.has_shift) node.shift = st.pop_expr();
    st.rule.body.emplace_back(std::move(node));
  }
};

template <> struct action<g::face_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.rule.body.emplace_back(ast::FaceDecl{st.statement_pos, std::move(st.names)});
    st.names.clear();
  }
};

template <> struct action<g::rule_name> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.rule.name = name_of(in);
  }
};

template <> struct action<g::corner_name> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.rule.corners.push_back(name_of(in));
  }
};

template <> struct action<g::rule_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.module.rules.push_back(std::move(st.rule));
    st.rule = ast::Rule{};
  }
};

template <> struct action<g::param_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.module.params.push_back(ast::Param{st.declared, st.pop_expr()});
  }
};

template <> struct action<g::start_point> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    auto xyz = st.pop_exprs(3);
    st.points.push_back({std::move(xyz[0]), std::move(xyz[1]), std::move(xyz[2])});
  }
};

template <> struct action<g::start_face> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.start_faces.push_back(ast::StartFace{st.statement_pos, std::move(st.points)});
    st.points.clear();
  }
};

template <> struct action<g::start_decl> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    if (st.module.start_pos)
      st.diagnostics.error(position_of(in), fmt::format("a file has one start shape; the first is at line {}",
                                                        st.module.start_pos->line));
    else
      st.module.start_pos = position_of(in);
    for (auto& f : st.start_faces) st.module.start.push_back(std::move(f));
    st.start_faces.clear();
  }
};

template <> struct action<g::kw_import> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.begin_statement(position_of(in));
    st.import = ast::Import{};
    st.import.pos = position_of(in);
  }
};

template <> struct action<g::imported_rule> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.import.rules.push_back(name_of(in));
  }
};

template <> struct action<g::import_path> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    const std::string quoted = in.string();
    st.import.path = quoted.substr(1, quoted.size() - 2);
    st.import.path_pos = position_of(in);
  }
};

template <> struct action<g::argument_name> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.argument = name_of(in);
  }
};

template <> struct action<g::import_argument> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.import.arguments.push_back(ast::ImportArgument{st.argument, st.pop_expr()});
  }
};

template <> struct action<g::import_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.module.imports.push_back(std::move(st.import));
    st.import = ast::Import{};
  }
};

template <> struct action<g::kw_expect> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.begin_statement(position_of(in));
    st.expectation = ast::Expectation{};
    st.expectation.pos = position_of(in);
  }
};

template <> struct action<g::expected_rule> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.expectation.of_rule = true;
    st.expectation.rule = name_of(in);
  }
};

template <> struct action<g::expected_generation> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.expectation.generation = in.string();
    st.expectation.generation_pos = position_of(in);
  }
};

template <> struct action<g::count_value> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.count = ast::ExpectedCount{position_of(in), in.string(), {}};
  }
};

template <> struct action<g::count_unit> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.count.unit = in.string();
    st.expectation.counts.push_back(std::move(st.count));
  }
};

template <> struct action<g::expected_tiling> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    if (st.expectation.tiles)
      st.diagnostics.error(position_of(in), "'tiles' is already expected in this block");
    st.expectation.tiles = position_of(in);
  }
};

template <> struct action<g::expect_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.module.expectations.push_back(std::move(st.expectation));
    st.expectation = ast::Expectation{};
  }
};

template <> struct action<g::track_count> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.tracks.count = in.string();
  }
};

template <typename Rule>
struct collects_tracks {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.tracks.pos = st.statement_pos;
    st.tracks.sizes = st.pop_exprs(st.exprs.size());
    auto& target = std::is_same_v<Rule, g::columns_decl> ? st.module.columns : st.module.rows;
    if (target)
      st.diagnostics.error(st.statement_pos, fmt::format("the {} are already given at line {}",
                                                         std::is_same_v<Rule, g::columns_decl> ? "columns" : "rows",
                                                         target->pos.line));
    else
      target = std::move(st.tracks);
    st.tracks = ast::Tracks{};
    (void)in;
  }
};
template <> struct action<g::kw_columns> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    // `columns` also selects panels inside a panel statement; only at the top does it begin one.
    if (!st.in_panel) st.begin_statement(position_of(in));
  }
};
template <> struct action<g::kw_rows> : action<g::kw_columns> {};
template <> struct action<g::columns_decl> : collects_tracks<g::columns_decl> {};
template <> struct action<g::rows_decl> : collects_tracks<g::rows_decl> {};

template <> struct action<g::kw_mesh> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.begin_statement(position_of(in));
    st.import = ast::Import{};
    st.import.pos = position_of(in);
  }
};
template <> struct action<g::mesh_decl> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    if (st.module.mesh)
      st.diagnostics.error(st.statement_pos, fmt::format("the mesh is already given at line {}", st.module.mesh->pos.line));
    else
      st.module.mesh = std::move(st.import);
    (void)in;
  }
};

template <> struct action<g::kw_panel> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.begin_statement(position_of(in));
    st.panel = ast::Panel{};
    st.panel.pos = position_of(in);
    st.import = ast::Import{};
    st.in_panel = true;
  }
};
template <> struct action<g::range_first> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.range = ast::Range{position_of(in), in.string(), {}, {}};
  }
};
template <> struct action<g::range_last> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.range.last = in.string();
  }
};
template <> struct action<g::range_step> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.range.step = in.string();
  }
};
template <> struct action<g::select_all> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.panel.all = true;
  }
};
template <> struct action<g::select_columns> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.panel.columns = st.range;
  }
};
template <> struct action<g::select_rows> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.panel.rows = st.range;
  }
};
template <> struct action<g::select_faces> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.panel.faces = st.range;
  }
};
template <> struct action<g::use_clause> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.import.pos = position_of(in);
    st.panel.use = std::move(st.import);
    st.import = ast::Import{};
  }
};
template <> struct action<g::generation_clause> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.panel.generation = st.pop_expr();
    st.panel.generation_pos = position_of(in);
  }
};
template <> struct action<g::mirror_axis> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.panel.mirror = in.peek_char();
  }
};
template <> struct action<g::rotation> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.panel.rotate = std::stoi(in.string());
  }
};
template <> struct action<g::panel_decl> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.module.panels.push_back(std::move(st.panel));
    st.panel = ast::Panel{};
    st.in_panel = false;
  }
};

}  // namespace

ast::Module parse(const Source& source, Diagnostics& diagnostics) {
  ast::Module module;
  ParseState state{diagnostics, module};
  pegtl::memory_input<> in(source.text(), source.name());
  try {
    pegtl::parse<g::file, action, control>(in, state);
  } catch (const pegtl::parse_error&) {
    // Already reported by control::raise; nothing more can be read past it.
  }
  return module;
}

}  // namespace anygeo
