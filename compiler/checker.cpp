#include "compiler/checker.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "api/anygeo.hpp"
#include "compiler/constant_folding.hpp"
#include "compiler/face_values.hpp"
#include "compiler/functions.hpp"
#include "compiler/nearest_name.hpp"
#include "compiler/unrolling.hpp"

namespace anygeo {

const char* describe(Symbol::Kind kind) {
  switch (kind) {
    case Symbol::Kind::param: return "parameter";
    case Symbol::Kind::corner: return "corner";
    case Symbol::Kind::node: return "node";
    case Symbol::Kind::aux: return "auxiliary node";
    case Symbol::Kind::let: return "scalar";
    case Symbol::Kind::face_value: return "per-face value";
  }
  return "name";
}

namespace {

// What an editor calls a symbol: per-face values (`area`, `generation`) are the language's own.
std::optional<NameKind> name_kind(Symbol::Kind kind) {
  switch (kind) {
    case Symbol::Kind::param: return NameKind::param;
    case Symbol::Kind::corner: return NameKind::corner;
    case Symbol::Kind::node:
    case Symbol::Kind::aux: return NameKind::node;
    case Symbol::Kind::let: return NameKind::let;
    case Symbol::Kind::face_value: return std::nullopt;
  }
  return std::nullopt;
}

// "corner 2 of rule T9 <A B C>"; a rule for any polygon's, unrolled, are one name to its author.
std::string corner_detail(const ast::Rule& r, int corner) {
  const std::string& name = r.corners[corner].text;
  if (name.find('[') != std::string::npos) {
    const std::string_view polygon = base_name(name);
    return fmt::format("the corners of rule {} <{}...>, {}[0] to {}[n - 1] on a face of n corners", r.name.text,
                       polygon, polygon, polygon);
  }
  std::string corners;
  for (const ast::Name& c : r.corners) corners += (corners.empty() ? "" : " ") + c.text;
  return fmt::format("corner {} of rule {} <{}>", corner + 1, r.name.text, corners);
}

class Checker {
 public:
  Checker(Diagnostics& d) : diag_(d) {}

  // Defines a name unless it is taken, in this scope or (for rule names) at file level; the
  // detail is what an editor's hover says of it.
  bool define(Scope& scope, const ast::Name& name, Symbol symbol, std::string detail) {
    if (const Symbol* old = scope.find(name.text)) {
      diag_.error(name.pos, fmt::format("'{}' is already defined as a {}", name.text, describe(old->kind)));
      diag_.note(old->pos, fmt::format("'{}' was defined here", name.text));
      return false;
    }
    scope.define(name.text, symbol);
    if (const std::optional<NameKind> kind = name_kind(symbol.kind))
      diag_.defined(name.text, *kind, {diag_.source(), name.pos}, std::move(detail));
    return true;
  }

  // Checks a scalar expression; marks the names it uses.
  void scalar(const ast::Expr& e, Scope& scope) {
    using Kind = ast::Expr::Kind;
    switch (e.kind) {
      case Kind::number: return;
      case Kind::name: {
        if (e.index) return element_outside_rule(e);
        Symbol* s = resolve(scope, e.text, e.pos, true);
        if (s && s->is_node())
          diag_.error(e.pos, fmt::format("'{}' is a {}, not a number; use {}.x, {}.y or {}.z", e.text,
                                         describe(s->kind), e.text, e.text, e.text));
        return;
      }
      case Kind::component:
        if (e.index) return element_outside_rule(e);
        node(e.text, e.pos, scope);
        return;
      case Kind::negate: scalar(*e.operands[0], scope); return;
      case Kind::binary: {
        scalar(*e.operands[0], scope);
        scalar(*e.operands[1], scope);
        if (e.op == '/') {
          auto divisor = fold_constant(*e.operands[1], scope);
          if (divisor && *divisor == 0.0f) diag_.error(e.pos, "division by zero: the divisor is always 0");
        }
        return;
      }
      case Kind::call: call(e, scope); return;
      case Kind::compare:
      case Kind::logical:
      case Kind::negation:
        diag_.error(e.pos, "a condition stands only in a rule's guard: rule NAME <A B C> when CONDITION { ... }");
        return;
    }
  }

  // A guard: comparisons of scalars, joined by and, or, not.
  void condition(const ast::Expr& e, Scope& scope) {
    using Kind = ast::Expr::Kind;
    switch (e.kind) {
      case Kind::compare:
        scalar(*e.operands[0], scope);
        scalar(*e.operands[1], scope);
        return;
      case Kind::logical:
        condition(*e.operands[0], scope);
        condition(*e.operands[1], scope);
        return;
      case Kind::negation: condition(*e.operands[0], scope); return;
      default:
        scalar(e, scope);
        diag_.error(e.pos,
                    "a guard is a condition: area > 0.001, generation < 6, random < 0.3, ... joined by and, "
                    "or, not; this is a number");
        return;
    }
  }

  // random(k): the face's k-th stream of chance, k a constant whole number.
  void random_stream(const ast::Expr& e, Scope& scope) {
    if (!rule_scope_) {
      diag_.error(e.pos, fmt::format("'{}' is a per-face value: only inside a rule", kRandomStream));
      return;
    }
    if (e.operands.size() != 1) {
      diag_.error(e.pos, fmt::format("random takes one argument, the stream, not {}: random(k)", e.operands.size()));
      return;
    }
    const std::size_t errors = diag_.error_count();
    scalar(*e.operands[0], scope);
    if (diag_.error_count() != errors) return;
    const auto k = fold_constant(*e.operands[0], scope);
    if (!k || !(*k >= 0) || *k != std::floor(*k) || *k > kMaxRandomStream)
      diag_.error(e.operands[0]->pos, fmt::format("random(k) takes a constant stream number k: a whole number from 0 "
                                                  "to {}, e.g. random(2)",
                                                  kMaxRandomStream));
  }

  // A rule's elements are unrolled away before it is checked (compiler/unrolling.hpp); one left
  // is in a parameter, a start point or a facade.
  void element_outside_rule(const ast::Expr& e) {
    diag_.error(e.pos,
                fmt::format("'{}[...]' is an element of a rule's corners or node array: only inside a rule for any "
                            "polygon, rule NAME <P...>",
                            e.text));
  }

  void call(const ast::Expr& e, Scope& scope) {
    if (e.text == kRandomStream) return random_stream(e, scope);
    const FunctionInfo* f = find_function(e.text);
    if (!f) {
      std::vector<std::string> names;
      for (const FunctionInfo& known : kFunctions) names.emplace_back(known.name);
      const std::optional<std::string> meant = nearest_name(e.text, names);
      diag_.error(e.pos,
                  fmt::format("unknown function '{}'; {}the functions are {}", e.text,
                              meant ? fmt::format("did you mean '{}'? ", *meant) : "",
                              listed(kFunctions, [](const FunctionInfo& f) { return std::string(f.signature); })));
      if (meant) diag_.fix({fmt::format("change '{}' to '{}'", e.text, *meant), e.pos, e.text.size(), *meant});
      return;
    }
    if (static_cast<int>(e.operands.size()) != f->arguments) {
      diag_.error(e.pos, fmt::format("{} takes {} argument{}, not {}: {}", f->name, f->arguments,
                                     f->arguments == 1 ? "" : "s", e.operands.size(), f->signature));
      return;
    }
    for (const ast::ExprPtr& arg : e.operands) {
      if (!f->takes_nodes) {
        scalar(*arg, scope);
      } else if (arg->kind != ast::Expr::Kind::name) {
        diag_.error(arg->pos, fmt::format("{} takes node names: {}", f->name, f->signature));
      } else {
        node(arg->text, arg->pos, scope);
      }
    }
  }

  // Resolves a name that must be a node (or corner); faces may not use auxiliary nodes.
  Symbol* node(const std::string& name, SourcePos pos, Scope& scope, bool as_face_corner = false) {
    Symbol* s = resolve(scope, name, pos);
    if (!s) return nullptr;
    if (!s->is_node()) {
      diag_.error(pos, fmt::format("'{}' is a {}, not a node", name, describe(s->kind)));
      return nullptr;
    }
    if (as_face_corner && s->kind == Symbol::Kind::aux) {
      diag_.error(pos,
                  fmt::format("'{}' is an auxiliary node and cannot be a face corner; declare it with 'node'", name));
      return nullptr;
    }
    return s;
  }

  // A scalar's name (may_be_param) that is unknown may be a parameter not yet declared.
  Symbol* resolve(Scope& scope, const std::string& name, SourcePos pos, bool may_be_param = false) {
    Symbol* s = scope.find_local(name);
    if (!s) s = const_cast<Symbol*>(scope.find(name));
    if (!s) {
      if (const FaceValueInfo* v = find_face_value(name)) return face_value(*v, pos);
      // An element (`q[1]`, of a rule for any polygon unrolled) is unknown until its iteration.
      if (name.ends_with(']'))
        diag_.error(pos, fmt::format("'{}' is not built yet: a loop builds one element per iteration, so build the "
                                     "array in a loop of its own before one that reads its other elements",
                                     name));
      else
        unknown_name(scope, name, pos, may_be_param);
      return nullptr;
    }
    s->used = true;
    if (name_kind(s->kind)) diag_.used({diag_.source(), pos}, base_name(name).size(), {diag_.source(), s->pos});
    return s;
  }

  // A per-face value that no name of the file shadows: defined in the rule's scope at its first use
  // (`corners` as the rule's constant size), so that a later `let` of that name is a clash.
  Symbol* face_value(const FaceValueInfo& v, SourcePos pos) {
    if (!rule_scope_) {
      diag_.error(pos, fmt::format("'{}' is a per-face value: only inside a rule", v.name));
      return nullptr;
    }
    Symbol symbol{Symbol::Kind::face_value, pos, 0, std::nullopt, true, v.value};
    if (v.value == FaceValue::corners) symbol.constant = static_cast<float>(rule_size_);
    return &rule_scope_->define(std::string(v.name), symbol);
  }

  // "unknown name 'ab'; did you mean 'ab1'?", with the edit that makes it so, and one that
  // declares it a parameter where a number is wanted.
  void unknown_name(const Scope& scope, const std::string& name, SourcePos pos, bool may_be_param) {
    std::vector<std::string> candidates;
    for (const Scope* s = &scope; s; s = s->parent())
      for (const auto& [defined, symbol] : s->locals())
        if (defined.find('[') == std::string::npos && (may_be_param || symbol.is_node())) candidates.push_back(defined);
    if (may_be_param)
      for (const FaceValueInfo& v : kFaceValues) candidates.emplace_back(v.name);
    std::sort(candidates.begin(), candidates.end());
    const std::optional<std::string> meant = nearest_name(name, candidates);
    diag_.error(pos, fmt::format("unknown name '{}'{}{}", name,
                                 name == "n" ? " (the corner count is 'n' only in rules for any polygon, <P...>)" : "",
                                 meant ? fmt::format("; did you mean '{}'?", *meant) : ""));
    if (meant) diag_.fix({fmt::format("change '{}' to '{}'", name, *meant), pos, name.size(), *meant});
    if (may_be_param && name != "n")
      diag_.fix(
          {fmt::format("declare parameter '{}'", name), param_insertion_, 0, fmt::format("param {} = 0\n", name)});
  }

  std::vector<Parameter> params(const std::vector<ast::Param>& params, const std::vector<ParamOverride>& overrides,
                                Scope& globals) {
    // A parameter that a quick fix declares goes with the others, or first in the file.
    if (!params.empty()) {
      const SourcePos first = params.front().name.pos;
      param_insertion_ = {first.byte - (first.column - 1), first.line, 1};
    }
    std::vector<Parameter> out;
    for (const ast::Param& p : params) {
      scalar(*p.value, globals);
      auto value = fold_constant(*p.value, globals);
      if (!value && !diag_.has_errors())
        diag_.error(p.value->pos, fmt::format("parameter '{}' must be a constant: numbers, other parameters, "
                                              "+ - * / and sqrt",
                                              p.name.text));
      define(globals, p.name, Symbol{Symbol::Kind::param, p.name.pos, 0, value.value_or(0.0f)}, p.written);
      out.push_back(parameter(p, value.value_or(0.0f), globals));
    }
    for (const ParamOverride& o : overrides) {
      Symbol* s = globals.find_local(o.name);
      if (!s) {
        const std::string names = listed(params, [](const ast::Param& p) { return p.name.text; });
        diag_.error_without_position(fmt::format("-D {}: the file has no parameter '{}'{}", o.name, o.name,
                                                 params.empty() ? std::string(" (it declares none)")
                                                                : fmt::format(" (its parameters: {})", names)));
        continue;
      }
      s->constant = o.value;
    }
    // Parameters that depend on overridden ones take the new values: fold again in order.
    if (!overrides.empty()) {
      for (const ast::Param& p : params) {
        bool overridden = false;
        for (const ParamOverride& o : overrides) overridden |= o.name == p.name.text;
        if (!overridden)
          if (auto v = fold_constant(*p.value, globals)) globals.find_local(p.name.text)->constant = v;
      }
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      Parameter& p = out[i];
      if (const Symbol* s = globals.find_local(p.name)) p.value = s->constant.value_or(p.value);
      if (p.value != p.default_value)
        diag_.redescribed({diag_.source(), p.pos}, fmt::format("{}, here {}", params[i].written, p.value));
    }
    return out;
  }

  Parameter parameter(const ast::Param& p, float value, Scope& globals) {
    Parameter out{p.name.text, value, value, 0, 1, p.min != nullptr, p.name.pos};
    if (!p.min) {
      if (value < 0 || value > 1) {
        const float reach = std::max(2 * std::fabs(value), 1.0f);
        out.min = value < 0 ? -reach : 0;
        out.max = reach;
      }
      return out;
    }
    const std::size_t errors = diag_.error_count();
    const auto bound = [&](const ast::Expr& e) {
      scalar(e, globals);
      auto v = fold_constant(e, globals);
      if (!v && diag_.error_count() == errors)
        diag_.error(e.pos, fmt::format("the range of '{}' must be constant: numbers and parameters", p.name.text));
      return v;
    };
    const auto min = bound(*p.min), max = bound(*p.max);
    if (!min || !max) return out;
    out.min = *min;
    out.max = *max;
    if (!(*min < *max))
      diag_.error(p.min->pos, fmt::format("the range of '{}' is empty: {} .. {}; the lowest value comes first",
                                          p.name.text, *min, *max));
    else if (!(value >= *min && value <= *max))
      diag_.error(p.value->pos,
                  fmt::format("'{}' = {} lies outside its range {} .. {}", p.name.text, value, *min, *max));
    return out;
  }

  void rule(const ast::Rule& r, Scope& scope) {
    const int size = static_cast<int>(r.corners.size());
    if (size < kMinFaceSize)
      diag_.error(r.name.pos, fmt::format("rule {} has {} corner{}; a polygon has at least {}", r.name.text, size,
                                          size == 1 ? "" : "s", kMinFaceSize));
    if (size > kMaxFaceSize)
      diag_.error(r.name.pos, fmt::format("rule {} has {} corners; the most a face may have is {}", r.name.text, size,
                                          kMaxFaceSize));
    for (int i = 0; i < size; ++i)
      define(scope, r.corners[i], Symbol{Symbol::Kind::corner, r.corners[i].pos, i, std::nullopt}, corner_detail(r, i));
    rule_scope_ = &scope;
    rule_size_ = size;
    if (r.guard) condition(*r.guard, scope);

    int faces = 0;
    for (const ast::Statement& st : r.body) {
      if (const auto* let = std::get_if<ast::LetDecl>(&st)) {
        scalar(*let->value, scope);
        const std::optional<float> value = fold_constant(*let->value, scope);
        define(scope, let->name, Symbol{Symbol::Kind::let, let->name.pos, 0, value},
               value ? fmt::format("{}, known before the run: {}", let->written, *value) : let->written);
      } else if (const auto* n = std::get_if<ast::NodeDecl>(&st)) {
        for (const ast::Name& arg : n->value.nodes) node(arg.text, arg.pos, scope);
        if (n->value.nodes.size() > static_cast<std::size_t>(kMaxFaceSize))
          diag_.error(n->value.pos, fmt::format("a centroid takes at most {} nodes, this one has {}", kMaxFaceSize,
                                                n->value.nodes.size()));
        for (const ast::ExprPtr& e : n->value.scalars) scalar(*e, scope);
        if (n->shift) scalar(*n->shift, scope);
        define(scope, n->name,
               Symbol{n->auxiliary ? Symbol::Kind::aux : Symbol::Kind::node, n->name.pos, 0, std::nullopt}, n->written);
      } else if (const auto* f = std::get_if<ast::FaceDecl>(&st)) {
        face(*f, scope);
        ++faces;
      }  // loops are unrolled before a rule is checked (compiler/unrolling.hpp)
    }
    std::vector<std::pair<const std::string*, const Symbol*>> unused;
    for (const auto& [name, s] : scope.locals())
      if (!s.used && s.kind != Symbol::Kind::corner) unused.emplace_back(&name, &s);
    rule_scope_ = nullptr;
    std::sort(unused.begin(), unused.end(), [](auto& a, auto& b) { return a.second->pos.byte < b.second->pos.byte; });
    for (auto [name, s] : unused) diag_.warning(s->pos, fmt::format("{} '{}' is never used", describe(s->kind), *name));
    if (faces == 0)
      diag_.warning(r.name.pos, fmt::format("rule {} makes no faces: its {}-gons vanish in the next generation",
                                            r.name.text, size));
  }

  void face(const ast::FaceDecl& f, Scope& scope) {
    const int size = static_cast<int>(f.corners.size());
    if (size < kMinFaceSize)
      diag_.error(f.pos, fmt::format("a face needs at least {} corners, this one has {}", kMinFaceSize, size));
    if (size > kMaxFaceSize)
      diag_.error(f.pos, fmt::format("a face has at most {} corners, this one has {}", kMaxFaceSize, size));
    for (int i = 0; i < size; ++i) {
      node(f.corners[i].text, f.corners[i].pos, scope, true);
      for (int j = 0; j < i; ++j)
        if (f.corners[j].text == f.corners[i].text) {
          diag_.error(f.corners[i].pos, fmt::format("'{}' is already a corner of this face", f.corners[i].text));
          break;
        }
    }
  }

  std::vector<std::vector<std::array<float, 3>>> start(const ast::Module& module, Scope& globals) {
    std::vector<std::vector<std::array<float, 3>>> faces;
    if (module.start.empty() && !module.start_pos) {
      faces.push_back({{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}});
      return faces;
    }
    if (module.start.empty()) diag_.error(*module.start_pos, "the start shape has no faces");
    for (const ast::StartFace& f : module.start) {
      const int size = static_cast<int>(f.points.size());
      if (size < kMinFaceSize || size > kMaxFaceSize)
        diag_.error(f.pos, fmt::format("a start face has {} to {} corners, this one has {}", kMinFaceSize, kMaxFaceSize,
                                       size));
      auto& face = faces.emplace_back();
      for (const auto& point : f.points) {
        auto& p = face.emplace_back();
        for (int k = 0; k < 3; ++k) {
          scalar(*point[k], globals);
          auto v = fold_constant(*point[k], globals);
          if (!v && !diag_.has_errors())
            diag_.error(point[k]->pos, "a start point's coordinates must be constants (numbers and parameters)");
          p[k] = v.value_or(0.0f);
        }
      }
    }
    return faces;
  }

 private:
  Diagnostics& diag_;
  Scope* rule_scope_ = nullptr;  // the scope of the rule being checked; none at file level
  SourcePos param_insertion_{0, 1, 1};
  int rule_size_ = 0;
};

}  // namespace

std::optional<float> check_constant(const ast::Expr& e, Scope& scope, Diagnostics& diagnostics) {
  Checker(diagnostics).scalar(e, scope);
  return fold_constant(e, scope);
}

bool never_runs(const ast::Rule& rule, const Scope& scope) {
  return rule.guard && fold_condition(*rule.guard, scope) == false;
}

std::string never_runs_message(const ast::Rule& rule) {
  return fmt::format("rule {} never runs: its guard is always false{}", rule.name.text,
                     rule.any_polygon ? " for every size it takes" : "");
}

std::unique_ptr<Scope> check_rule(const ast::Rule& rule, const Scope& parent, Diagnostics& diagnostics) {
  auto scope = std::make_unique<Scope>(&parent);
  Checker(diagnostics).rule(rule, *scope);
  return scope;
}

std::unique_ptr<Scope> check_params(const std::vector<ast::Param>& params, const std::vector<ParamOverride>& overrides,
                                    Diagnostics& diagnostics) {
  auto globals = std::make_unique<Scope>();
  Checker(diagnostics).params(params, overrides, *globals);
  return globals;
}

CheckedModule check(const ast::Module& module, const std::vector<ParamOverride>& overrides, Diagnostics& diagnostics) {
  CheckedModule out;
  Checker checker(diagnostics);
  out.params = checker.params(module.params, overrides, *out.globals);
  for (const ast::Rule& r : module.rules) {
    out.rule_scopes.push_back(std::make_unique<Scope>(out.globals.get()));
    // A rule for any polygon is checked as each of its sizes (compiler/specialisation.hpp), and
    // may never run at some of them: only one whose guard fails at every size never runs.
    if (!check_polygon_syntax(r, module.params, diagnostics) || r.any_polygon) continue;
    checker.rule(r, *out.rule_scopes.back());
    if (never_runs(r, *out.rule_scopes.back())) diagnostics.warning(r.name.pos, never_runs_message(r));
  }
  out.start = checker.start(module, *out.globals);
  return out;
}

}  // namespace anygeo
