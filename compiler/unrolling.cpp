#include "compiler/unrolling.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

#include <fmt/format.h>

namespace anygeo {
namespace {

// The names a rule declares, with and without an index, at any depth.
void collect_declarations(const std::vector<ast::Statement>& body, std::set<std::string>& arrays,
                          std::set<std::string>& plain, std::unordered_map<std::string, SourcePos>& loop_variables) {
  for (const ast::Statement& st : body) {
    const ast::Name* declared = nullptr;
    if (const auto* let = std::get_if<ast::LetDecl>(&st)) declared = &let->name;
    if (const auto* node = std::get_if<ast::NodeDecl>(&st)) declared = &node->name;
    if (declared) (declared->index ? arrays : plain).insert(declared->text);
    if (const auto* loop = std::get_if<ast::ForStatement>(&st)) {
      loop_variables.try_emplace(loop->variable.text, loop->pos);
      collect_declarations(loop->body, arrays, plain, loop_variables);
    }
  }
}

class PolygonSyntax {
 public:
  PolygonSyntax(const ast::Rule& rule, const std::vector<ast::Param>& params, Diagnostics& diagnostics)
      : rule_(rule), diag_(diagnostics) {
    for (const ast::Param& p : params) params_.insert(p.name.text);
    collect_declarations(rule.body, arrays_, plain_, loop_variables_);
  }

  bool run() {
    const std::size_t errors = diag_.error_count();
    if (rule_.guard) expr(*rule_.guard);
    statements(rule_.body);
    return diag_.error_count() == errors;
  }

 private:
  bool any_polygon() const { return rule_.any_polygon; }
  const std::string& polygon() const { return rule_.polygon.text; }
  bool is_array(const std::string& name) const { return name == polygon() || arrays_.contains(name); }

  void fixed_size_only(SourcePos pos, const std::string& what) {
    diag_.error(pos, fmt::format("{} is for rules of any polygon, `rule {} <P...>`; rule {} has {} corners", what,
                                 rule_.name.text, rule_.name.text, rule_.corners.size()));
  }

  void statements(const std::vector<ast::Statement>& body) {
    for (const ast::Statement& st : body) std::visit([this](const auto& s) { statement(s); }, st);
  }

  void statement(const ast::LetDecl& let) {
    expr(*let.value);
    declared(let.name);
  }
  void statement(const ast::NodeDecl& node) {
    const bool spreads = node.value.kind == ast::Construction::Kind::centroid;
    for (const ast::Name& n : node.value.nodes) reference(n, spreads ? nullptr : "a centroid's or a face's corners");
    for (const ast::ExprPtr& e : node.value.scalars) expr(*e);
    if (node.shift) expr(*node.shift);
    declared(node.name);
  }
  void statement(const ast::FaceDecl& face) {
    for (const ast::Name& n : face.corners) reference(n, nullptr);
  }
  void statement(const ast::ForStatement& loop) {
    if (!any_polygon()) return fixed_size_only(loop.pos, "'for'");
    if (loop_) {
      diag_.error(loop.pos,
                  fmt::format("a loop inside a loop: loops do not nest (this one is inside the loop at line {})",
                              loop_->pos.line));
      return;
    }
    const std::string& v = loop.variable.text;
    const char* hidden = v == polygon()        ? "the rule's corners"
                         : v == "n"            ? "the corner count, n"
                         : plain_.contains(v)  ? "a name of this rule"
                         : arrays_.contains(v) ? "a node array of this rule"
                         : params_.contains(v) ? "a parameter"
                                               : nullptr;
    if (hidden)
      diag_.error(loop.variable.pos,
                  fmt::format("the loop variable '{}' would hide {}; choose another name", v, hidden));
    diag_.defined(v, NameKind::loop, {diag_.source(), loop.variable.pos},
                  fmt::format("for {} {{ ... }}: the loop's variable, each corner's index, 0 to n - 1", v));
    loop_ = &loop;
    statements(loop.body);
    loop_ = nullptr;
    elements_.clear();
  }

  void declared(const ast::Name& name) {
    if (!any_polygon()) {
      if (name.index) fixed_size_only(name.pos, fmt::format("an array '{}[...]'", name.text));
      return;
    }
    if (name.text == "n")
      diag_.error(name.pos, "'n' is the corner count in a rule for any polygon; choose another name");
    if (name.text == polygon())
      diag_.error(name.pos, fmt::format("'{}' names the rule's corners; choose another name", name.text));
    if (loop_ && !name.index)
      diag_.error(name.pos, fmt::format("'{}' is declared in a loop, once per corner: make it an array, '{}[{}]'",
                                        name.text, name.text, loop_->variable.text));
    if (!loop_ && name.index)
      diag_.error(name.pos,
                  fmt::format("an array's elements, '{}[...]', are declared in a loop: for i {{ ... }}", name.text));
    if (name.index) {
      index(*name.index);
      if (loop_) elements_.insert(name.text);
    }
  }

  // A node named where one is expected; `spread_refused` says where a spread may stand instead,
  // when it may not stand here.
  void reference(const ast::Name& name, const char* spread_refused) {
    if (!any_polygon()) {
      if (name.index) fixed_size_only(name.pos, fmt::format("an element '{}[...]'", name.text));
      if (name.spread) fixed_size_only(name.pos, fmt::format("a spread '{}...'", name.text));
      return;
    }
    if (name.spread) {
      if (spread_refused)
        diag_.error(name.pos,
                    fmt::format("'{}...' stands for several nodes: only among {}", name.text, spread_refused));
      else if (!is_array(name.text))
        diag_.error(name.pos,
                    fmt::format("'{}' is not an array: only the corners, {}..., and node arrays (node e[i] = ...) "
                                "spread",
                                name.text, polygon()));
      return;
    }
    if (name.index) {
      if (!is_array(name.text))
        diag_.error(name.pos,
                    fmt::format("'{}' is not an array: only the corners, {}[...], and node arrays (node e[i] = ...) "
                                "take an index",
                                name.text, polygon()));
      index(*name.index);
      return;
    }
    if (name.text == polygon())
      diag_.error(name.pos,
                  fmt::format("'{}' is every corner: take one, {}[0], or all, {}...", name.text, name.text, name.text));
    else if (arrays_.contains(name.text) && !elements_.contains(name.text))
      diag_.error(name.pos, fmt::format("'{}' is a node array: take one element, {}[0], or all, {}...", name.text,
                                        name.text, name.text));
  }

  // A scalar expression: names of nodes in it may be elements; a loop variable is a number in its loop.
  void expr(const ast::Expr& e) {
    using Kind = ast::Expr::Kind;
    if (e.kind == Kind::name || e.kind == Kind::component) {
      ast::Name name{e.text, e.pos, e.index, false};
      if (!e.index && e.kind == Kind::name && any_polygon()) out_of_loop(name);
      if (!e.index && e.kind == Kind::name) loop_variable_used(e);
      reference(name, nullptr);
    }
    for (const ast::ExprPtr& operand : e.operands) expr(*operand);
  }

  // The loop's variable, where it is used in its loop: for an editor's references.
  void loop_variable_used(const ast::Expr& e) {
    if (loop_ && loop_->variable.text == e.text)
      diag_.used({diag_.source(), e.pos}, e.text.size(), {diag_.source(), loop_->variable.pos});
  }

  // A loop's variable used outside it (and meaning nothing else there).
  bool out_of_loop(const ast::Name& name) {
    const auto loop = loop_variables_.find(name.text);
    if (loop == loop_variables_.end() || (loop_ && loop_->variable.text == name.text)) return false;
    if (plain_.contains(name.text) || params_.contains(name.text) || name.text == "n") return false;
    diag_.error(name.pos, fmt::format("'{}' is the variable of the loop at line {}: it has a value only inside it",
                                      name.text, loop->second.line));
    return true;
  }

  // An index: integer literals, `n` and the loop's variable, + - * and parentheses.
  void index(const ast::Expr& e) {
    using Kind = ast::Expr::Kind;
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    const bool integer = e.kind == Kind::number && std::all_of(e.text.begin(), e.text.end(), digit);
    const bool name = e.kind == Kind::name && !e.index;
    const bool known = name && (e.text == "n" || (loop_ && loop_->variable.text == e.text));
    if (known) loop_variable_used(e);
    if (name && !known && out_of_loop(ast::Name{e.text, e.pos, nullptr, false})) return;
    if (!(integer || known || e.kind == Kind::negate || (e.kind == Kind::binary && e.op != '/'))) {
      diag_.error(e.pos,
                  loop_ ? fmt::format("an index is a whole number made of '{}', n and integer literals, with + - * "
                                      "and parentheses",
                                      loop_->variable.text)
                        : std::string("an index outside a loop is a whole number made of n and integer literals, "
                                      "with + - * and parentheses"));
      return;
    }
    for (const ast::ExprPtr& operand : e.operands) index(*operand);
  }

  const ast::Rule& rule_;
  Diagnostics& diag_;
  std::set<std::string> params_, arrays_, plain_;
  std::unordered_map<std::string, SourcePos> loop_variables_;
  const ast::ForStatement* loop_ = nullptr;
  std::set<std::string> elements_;  // the arrays the current loop has declared its element of
};

class Unrolling {
 public:
  Unrolling(const ast::Rule& rule, int size) : rule_(rule), size_(size) {}

  ast::Rule run() {
    ast::Rule out;
    out.name = rule_.name;
    out.is_default = rule_.is_default;
    out.guard = expr(rule_.guard);  // `n` and `P[..]` in it are this size's
    for (int k = 0; k < size_; ++k) out.corners.push_back(ast::Name{element(rule_.polygon.text, k), rule_.polygon.pos});
    statements(rule_.body, out.body);
    return out;
  }

 private:
  static std::string element(const std::string& array, std::int64_t k) { return fmt::format("{}[{}]", array, k); }

  // The index modulo the size, computed modulo the size all along, so that no literal or product
  // can overflow.
  std::int64_t wrapped(const ast::Expr& e) const {
    using Kind = ast::Expr::Kind;
    switch (e.kind) {
      case Kind::number: {
        std::int64_t v = 0;
        for (char digit : e.text) v = (v * 10 + (digit - '0')) % size_;
        return v;
      }
      case Kind::name: return e.text == "n" ? 0 : *loop_value_;
      case Kind::negate: return (size_ - wrapped(*e.operands[0])) % size_;
      case Kind::binary: {
        const std::int64_t a = wrapped(*e.operands[0]), b = wrapped(*e.operands[1]);
        return (e.op == '+' ? a + b : e.op == '-' ? a - b + size_ : a * b) % size_;
      }
      default: return 0;  // refused by check_polygon_syntax
    }
  }

  // A name as it reads in this iteration: an element by its index, an array's own element of
  // this iteration by its plain name.
  std::string text(const std::string& name, const std::shared_ptr<const ast::Expr>& index) const {
    if (index) return element(name, wrapped(*index));
    const auto it = elements_.find(name);
    return it == elements_.end() ? name : it->second;
  }

  void names(const ast::Name& n, std::vector<ast::Name>& out) const {
    if (!n.spread) return out.push_back(ast::Name{text(n.text, n.index), n.pos});
    for (int k = 0; k < size_; ++k) out.push_back(ast::Name{element(n.text, k), n.pos});
  }
  std::vector<ast::Name> names(const std::vector<ast::Name>& in) const {
    std::vector<ast::Name> out;
    for (const ast::Name& n : in) names(n, out);
    return out;
  }

  ast::Name declared(const ast::Name& n) {
    ast::Name out{text(n.text, n.index), n.pos};
    if (n.index) elements_[n.text] = out.text;
    return out;
  }

  static ast::ExprPtr number(std::int64_t v, SourcePos pos) {
    auto e = std::make_unique<ast::Expr>();
    e->kind = ast::Expr::Kind::number;
    e->pos = pos;
    e->number = static_cast<float>(v);
    e->text = std::to_string(v);
    return e;
  }

  ast::ExprPtr expr(const ast::Expr& e) const {
    using Kind = ast::Expr::Kind;
    if (e.kind == Kind::name && !e.index) {
      if (loop_value_ && e.text == loop_->variable.text) return number(*loop_value_, e.pos);
      if (e.text == "n") return number(size_, e.pos);
    }
    auto out = std::make_unique<ast::Expr>();
    out->kind = e.kind;
    out->pos = e.pos;
    out->number = e.number;
    out->text = e.kind == Kind::name || e.kind == Kind::component ? text(e.text, e.index) : e.text;
    out->op = e.op;
    for (const ast::ExprPtr& operand : e.operands) out->operands.push_back(expr(*operand));
    return out;
  }
  ast::ExprPtr expr(const ast::ExprPtr& e) const { return e ? expr(*e) : nullptr; }

  void statements(const std::vector<ast::Statement>& body, std::vector<ast::Statement>& out) {
    for (const ast::Statement& st : body) std::visit([&](const auto& s) { statement(s, out); }, st);
  }

  void statement(const ast::LetDecl& let, std::vector<ast::Statement>& out) {
    ast::ExprPtr value = expr(let.value);
    out.emplace_back(ast::LetDecl{declared(let.name), std::move(value), let.written});
  }
  void statement(const ast::NodeDecl& node, std::vector<ast::Statement>& out) {
    ast::Construction value{node.value.kind, node.value.pos, names(node.value.nodes), {}};
    for (const ast::ExprPtr& e : node.value.scalars) value.scalars.push_back(expr(e));
    ast::ExprPtr shift = expr(node.shift);
    out.emplace_back(
        ast::NodeDecl{node.auxiliary, declared(node.name), std::move(value), std::move(shift), node.written});
  }
  void statement(const ast::FaceDecl& face, std::vector<ast::Statement>& out) {
    ast::FaceDecl copy = face;  // whatever else a face statement says is the same at every size
    copy.corners = names(face.corners);
    out.emplace_back(std::move(copy));
  }
  void statement(const ast::ForStatement& loop, std::vector<ast::Statement>& out) {
    loop_ = &loop;
    for (int k = 0; k < size_; ++k) {
      loop_value_ = k;
      elements_.clear();
      statements(loop.body, out);
    }
    loop_ = nullptr;
    loop_value_.reset();
    elements_.clear();
  }

  const ast::Rule& rule_;
  const int size_;
  const ast::ForStatement* loop_ = nullptr;
  std::optional<std::int64_t> loop_value_;
  std::unordered_map<std::string, std::string> elements_;  // array -> its element of this iteration
};

}  // namespace

bool check_polygon_syntax(const ast::Rule& rule, const std::vector<ast::Param>& params, Diagnostics& diagnostics) {
  return PolygonSyntax(rule, params, diagnostics).run();
}

ast::Rule unroll(const ast::Rule& rule, int size) { return Unrolling(rule, size).run(); }

}  // namespace anygeo
