#include "compiler/parser.hpp"

#include "compiler/parse_actions.hpp"

namespace anygeo {
namespace {

namespace r = grammar::rules;
using parsing::as_written;
using parsing::name_of;
using parsing::position_of;

// The pieces of the rule, start shape, import or expectation being parsed.
struct RuleFileState : parsing::ParseState {
  explicit RuleFileState(Diagnostics& d, ast::Module& m) : ParseState(d, m.params), module(m) {}
  ast::Module& module;

  std::vector<ast::Name> names;
  bool auxiliary = false;
  ast::Construction construction;
  bool has_shift = false;
  ast::Rule rule;
  std::vector<ast::Name> condition_words;  // comparison operators, `and`, `or`: each until its tail
  ast::FaceTarget target;
  std::optional<ast::Name> material;
  std::vector<std::array<ast::ExprPtr, 3>> points;
  std::vector<ast::StartFace> start_faces;
  ast::Expectation expectation;
  ast::ExpectedCount count;
  ast::Name reference;  // the name of the node reference being read, before its index or `...`
  struct OpenLoop {
    std::size_t first_statement;  // where its statements begin in the rule's body
    ast::ForStatement loop;
  };
  std::vector<OpenLoop> loops;

  void begin_statement(SourcePos pos) {
    ParseState::begin_statement(pos);
    names.clear();
    points.clear();
    has_shift = false;
    condition_words.clear();
    target = ast::FaceTarget{};
    material.reset();
  }
};

template <typename Rule>
struct action : parsing::action<Rule> {};

template <typename Keyword>
struct begins_statement {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.begin_statement(position_of(in));
    st.auxiliary = std::is_same_v<Keyword, r::kw_aux>;
  }
};
template <>
struct action<r::kw_let> : begins_statement<r::kw_let> {};
template <>
struct action<r::kw_node> : begins_statement<r::kw_node> {};
template <>
struct action<r::kw_aux> : begins_statement<r::kw_aux> {};
template <>
struct action<r::kw_face> : begins_statement<r::kw_face> {};
template <>
struct action<r::kw_start> : begins_statement<r::kw_start> {};

template <>
struct action<r::kw_rule> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.begin_statement(position_of(in));
    st.rule = ast::Rule{};
    st.loops.clear();
  }
};

template <>
struct action<r::reference_name> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.reference = name_of(in);
  }
};

// `A`, `P[i]` (its index the last one read) or `P...`.
template <typename Input>
ast::Name node_reference(const Input& in, RuleFileState& st) {
  ast::Name name = st.reference;
  const std::string text = in.string();
  name.spread = text.ends_with("...");
  if (text.back() == ']') name.index = std::move(st.index);
  return name;
}

struct collects_reference {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.names.push_back(node_reference(in, st));
  }
};
template <>
struct action<r::node_argument> : collects_reference {};
template <>
struct action<r::face_corner> : collects_reference {};

template <>
struct action<r::declared_index> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.declared.index = st.pop_expr();
  }
};

template <>
struct action<r::kw_for> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.begin_statement(position_of(in));
    st.loops.push_back({st.rule.body.size(), ast::ForStatement{position_of(in), {}, {}}});
  }
};

template <>
struct action<r::loop_variable> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.loops.back().loop.variable = name_of(in);
  }
};

// The statements parsed since the loop opened are its body.
template <>
struct action<r::for_statement> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    RuleFileState::OpenLoop open = std::move(st.loops.back());
    st.loops.pop_back();
    auto& body = st.rule.body;
    const auto first = body.begin() + static_cast<std::ptrdiff_t>(std::min(open.first_statement, body.size()));
    open.loop.body.assign(std::make_move_iterator(first), std::make_move_iterator(body.end()));
    body.erase(first, body.end());
    body.emplace_back(std::move(open.loop));
  }
};

template <>
struct action<r::any_polygon> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.rule.any_polygon = true;
    st.rule.polygon = st.rule.corners.back();
    st.rule.corners.pop_back();
  }
};

struct collects_condition_word {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.condition_words.push_back(name_of(in));
  }
};

template <ast::Construction::Kind Kind, std::size_t ScalarCount>
struct builds_construction {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.construction = ast::Construction{Kind, position_of(in), std::move(st.names), st.pop_exprs(ScalarCount)};
    st.names.clear();
  }
};
template <>
struct action<r::edge_call> : builds_construction<ast::Construction::Kind::edge, 1> {};
template <>
struct action<r::centroid_call> : builds_construction<ast::Construction::Kind::centroid, 0> {};
template <>
struct action<r::mid_call> : builds_construction<ast::Construction::Kind::mid, 0> {};
template <>
struct action<r::point_call> : builds_construction<ast::Construction::Kind::point, 3> {};
template <>
struct action<r::copy_of> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.construction = ast::Construction{ast::Construction::Kind::copy, position_of(in), {node_reference(in, st)}, {}};
  }
};

template <>
struct action<r::shift> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.has_shift = true;
  }
};

template <>
struct action<r::let_decl> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.rule.body.emplace_back(ast::LetDecl{st.declared, st.pop_expr(), as_written(in)});
  }
};

template <>
struct action<r::node_decl> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    ast::NodeDecl node{st.auxiliary, st.declared, std::move(st.construction), nullptr, as_written(in)};
    if (st.has_shift) node.shift = st.pop_expr();
    st.rule.body.emplace_back(std::move(node));
  }
};

template <>
struct action<r::material_name> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    const std::string quoted = in.string();
    const ast::Name material{quoted.substr(1, quoted.size() - 2), position_of(in)};
    if (st.material)
      st.diagnostics.error(material.pos,
                           fmt::format("a face has one material; this one is already \"{}\"", st.material->text));
    else if (material.text.empty())
      st.diagnostics.error(material.pos, "a material's name is not empty: material \"brass\"");
    st.material = material;
  }
};

template <>
struct action<r::label> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    using Kind = ast::FaceTarget::Kind;
    const ast::Name label = name_of(in);
    if (st.target.kind != Kind::none)
      st.diagnostics.error(label.pos,
                           fmt::format("a face goes to one place; this one already goes -> {}", st.target.label.text));
    st.target = {label.text == "keep" ? Kind::keep : label.text == "drop" ? Kind::drop : Kind::rule, label};
  }
};

template <>
struct action<r::face_decl> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.rule.body.emplace_back(
        ast::FaceDecl{st.statement_pos, std::move(st.names), std::move(st.target), std::move(st.material)});
    st.names.clear();
  }
};

// Conditions are built on the expression stack: a tail takes its operator and its two operands.
template <>
struct action<r::compare_op> : collects_condition_word {};
template <>
struct action<r::kw_and> : collects_condition_word {};
template <>
struct action<r::kw_or> : collects_condition_word {};

template <ast::Expr::Kind Kind>
struct folds_condition {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    ast::Name word = std::move(st.condition_words.back());
    st.condition_words.pop_back();
    auto e = parsing::make_expr(Kind, word.pos);
    e->text = std::move(word.text);
    e->operands = st.pop_exprs(2);
    st.exprs.push_back(std::move(e));
  }
};
template <>
struct action<r::comparison_tail> : folds_condition<ast::Expr::Kind::compare> {};
template <>
struct action<r::conjunction_tail> : folds_condition<ast::Expr::Kind::logical> {};
template <>
struct action<r::disjunction_tail> : folds_condition<ast::Expr::Kind::logical> {};

template <>
struct action<r::negated> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    auto e = parsing::make_expr(ast::Expr::Kind::negation, position_of(in));
    e->text = "not";
    e->operands.push_back(st.pop_expr());
    st.exprs.push_back(std::move(e));
  }
};

template <>
struct action<r::guard> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.rule.guard = st.pop_expr();
  }
};

template <>
struct action<r::default_marker> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.rule.is_default = true;
  }
};

template <>
struct action<r::rule_name> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.rule.name = name_of(in);
  }
};

template <>
struct action<r::corner_name> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.rule.corners.push_back(name_of(in));
  }
};

template <>
struct action<r::rule_decl> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.module.rules.push_back(std::move(st.rule));
    st.rule = ast::Rule{};
  }
};

template <>
struct action<r::start_point> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    auto xyz = st.pop_exprs(3);
    st.points.push_back({std::move(xyz[0]), std::move(xyz[1]), std::move(xyz[2])});
  }
};

template <>
struct action<r::start_face> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.start_faces.push_back(ast::StartFace{st.statement_pos, std::move(st.points)});
    st.points.clear();
  }
};

template <>
struct action<r::start_decl> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    if (st.module.start_pos)
      st.diagnostics.error(position_of(in), fmt::format("a file has one start shape; the first is at line {}",
                                                        st.module.start_pos->line));
    else
      st.module.start_pos = position_of(in);
    for (auto& f : st.start_faces) st.module.start.push_back(std::move(f));
    st.start_faces.clear();
  }
};

template <>
struct action<r::kw_import> : parsing::begins_naming_a_file {};

template <>
struct action<r::imported_rule> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.import.rules.push_back(name_of(in));
  }
};

template <>
struct action<r::import_decl> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.module.imports.push_back(std::move(st.import));
    st.import = ast::Import{};
  }
};

template <>
struct action<r::kw_expect> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.begin_statement(position_of(in));
    st.expectation = ast::Expectation{};
    st.expectation.pos = position_of(in);
  }
};

template <>
struct action<r::expected_rule> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.expectation.of_rule = true;
    st.expectation.rule = name_of(in);
  }
};

template <>
struct action<r::expected_size> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.expectation.size = in.string();
    st.expectation.size_pos = position_of(in);
  }
};

template <>
struct action<r::expected_generation> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.expectation.generation = in.string();
    st.expectation.generation_pos = position_of(in);
  }
};

template <>
struct action<r::count_value> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.count = ast::ExpectedCount{position_of(in), in.string(), {}};
  }
};

template <>
struct action<r::count_unit> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    st.count.unit = in.string();
    st.expectation.counts.push_back(std::move(st.count));
  }
};

template <>
struct action<r::expected_tiling> {
  template <typename Input>
  static void apply(const Input& in, RuleFileState& st) {
    if (st.expectation.tiles) st.diagnostics.error(position_of(in), "'tiles' is already expected in this block");
    st.expectation.tiles = position_of(in);
  }
};

template <>
struct action<r::expect_decl> {
  template <typename Input>
  static void apply(const Input&, RuleFileState& st) {
    st.module.expectations.push_back(std::move(st.expectation));
    st.expectation = ast::Expectation{};
  }
};

}  // namespace

ast::Module parse(const Source& source, Diagnostics& diagnostics) {
  ast::Module module;
  RuleFileState state{diagnostics, module};
  parsing::parse_file<r::file, action>(source, state);
  return module;
}

}  // namespace anygeo
