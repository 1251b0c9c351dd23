#include "compiler/linker.hpp"

#include <algorithm>
#include <functional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/anygeo.hpp"
#include "compiler/constant_folding.hpp"
#include "compiler/nearest_name.hpp"
#include "compiler/parser.hpp"

namespace anygeo {

// A rule as one file sees it: written there, or imported (then `use` is the import's name).
struct VisibleRule {
  const ast::Rule* rule;
  const Scope* scope;
  const Source* source;
  SourcePos use;
};

struct Linker::Module {
  const Source* source = nullptr;
  ast::Module ast;
  CheckedModule checked;
  bool failed = false;  // it, or a file it imports, has errors: its rule set is not to be judged
  std::vector<VisibleRule> rules;
  std::array<std::vector<std::uint32_t>, kMaxFaceSize + 1> chains;  // by size, indexes into `rules`
  std::vector<std::pair<const ast::Rule*, Expectation>> rule_expectations;
  std::vector<Expectation> generation_expectations;

  std::string rule_names() const {
    return listed(rules, [](const VisibleRule& r) { return r.rule->name.text; });
  }
};

namespace {

std::filesystem::path identity_of(const std::string& path) {
  std::error_code error;
  const auto canonical = std::filesystem::weakly_canonical(path, error);
  return error ? std::filesystem::path(path).lexically_normal() : canonical;
}

// A rule takes every face offered it unless its guard may fail (a guard always true is none).
bool guarded(const VisibleRule& r) { return r.rule->guard && fold_condition(*r.rule->guard, *r.scope) != true; }

// The rules for any polygon (`<P...>`, no corners of their own) share size 0: their chain is
// built by the same logic, and takes the sizes no fixed-size rule takes (compiler/specialisation).
std::size_t size_of(const VisibleRule& r) { return r.rule->corners.size(); }

std::string polygons(std::size_t size) {
  return size ? fmt::format("{}-gons", size) : std::string("polygons no fixed-size rule takes");
}
std::string unguarded(std::size_t size) {
  return size ? fmt::format("has {} corners and no guard", size) : std::string("is for any polygon and has no guard");
}
std::string of_size(std::size_t size) {
  return size ? fmt::format("of {} corners", size) : std::string("for any polygon");
}

// "rule T9 <A B C>, guarded; expect rule T9 { 4 triangles, 12 nodes, tiles }": what an editor's
// hover says of a rule.
std::string rule_detail(const ast::Rule& r, const std::vector<ast::Expectation>& expectations) {
  std::string corners = r.any_polygon ? r.polygon.text + "..." : std::string();
  for (const ast::Name& c : r.corners) corners += (corners.empty() ? "" : " ") + c.text;
  std::string out = fmt::format("{}rule {} <{}>{}", r.is_default ? "default " : "", r.name.text, corners,
                                r.guard ? ", guarded (when ...)" : "");
  for (const ast::Expectation& e : expectations) {
    if (!e.of_rule || e.rule.text != r.name.text) continue;
    std::vector<std::string> counts;
    for (const ast::ExpectedCount& c : e.counts) counts.push_back(c.value + " " + c.unit);
    if (e.tiles) counts.emplace_back("tiles");
    out += fmt::format("; expect rule {}{} {{ {} }}", r.name.text, e.size.empty() ? "" : " <" + e.size + ">",
                       fmt::join(counts, ", "));
  }
  return out;
}

// Whether a face of this many corners may be sent to the rule.
bool takes_size(const ast::Rule& rule, std::size_t size) {
  return rule.any_polygon ? size >= static_cast<std::size_t>(kMinFaceSize) : rule.corners.size() == size;
}

// Each face statement of a body, those in loops too.
void for_each_face(const std::vector<ast::Statement>& body, const std::function<void(const ast::FaceDecl&)>& f) {
  for (const ast::Statement& st : body) {
    if (const auto* face = std::get_if<ast::FaceDecl>(&st)) f(*face);
    if (const auto* loop = std::get_if<ast::ForStatement>(&st)) for_each_face(loop->body, f);
  }
}

const VisibleRule* find_rule(const std::vector<VisibleRule>& rules, const std::string& name) {
  for (const VisibleRule& r : rules)
    if (r.rule->name.text == name) return &r;
  return nullptr;
}

}  // namespace

// Parsing a file twice (here, then to load it) is cheap next to a confusing message.
std::optional<std::vector<std::string>> parameter_names(const Source& source) {
  Diagnostics scratch(&source);
  const ast::Module module = parse(source, scratch);
  if (scratch.has_errors()) return std::nullopt;
  std::vector<std::string> names;
  for (const ast::Param& p : module.params) names.push_back(p.name.text);
  return names;
}

void report_unknown_argument(const ast::Name& argument, const std::string& path, const std::vector<std::string>& names,
                             Diagnostics& diagnostics) {
  diagnostics.error(argument.pos,
                    fmt::format("{} has no parameter '{}'{}", path, argument.text,
                                names.empty() ? std::string(" (it declares none)")
                                              : fmt::format(" (its parameters: {})", fmt::join(names, ", "))));
}

Linker::Linker(Diagnostics& diagnostics, SourceReader read) : diagnostics_(diagnostics), read_(std::move(read)) {}
Linker::~Linker() = default;

std::optional<LinkedSubdivision> Linker::link(const Source& main, const std::vector<ParamOverride>& overrides) {
  Module& module = load(main, overrides);
  diagnostics_.set_source(&main);
  if (module.rules.empty() && !module.failed)
    diagnostics_.error(SourcePos{0, 1, 1},
                       "the file has no rules; a subdivision needs at least one: rule NAME <A B C> { ... }");
  if (diagnostics_.has_errors()) return std::nullopt;

  warn_unreached(module);
  LinkedSubdivision out;
  for (const VisibleRule& r : module.rules) out.rules.push_back({r.rule, r.scope, r.source, r.use});
  out.rules_for_size = module.chains;
  // Every file's expectations of a rule that is in this run, whoever imported it.
  for (const Module& m : modules_)
    for (const auto& [rule, expectation] : m.rule_expectations)
      for (std::size_t i = 0; i < out.rules.size(); ++i)
        if (out.rules[i].rule == rule) {
          out.expectations.push_back(expectation);
          out.expectations.back().rule = static_cast<int>(i);
        }
  for (const Expectation& e : module.generation_expectations) out.expectations.push_back(e);
  out.start = module.checked.start;
  out.start_written = module.ast.start_pos.has_value();
  out.params = module.checked.params;
  out.globals = module.checked.globals.get();
  return out;
}

Linker::Module& Linker::load(const Source& source, const std::vector<ParamOverride>& overrides) {
  Module& module = modules_.emplace_back();
  module.source = &source;
  loading_.push_back(identity_of(source.name()));
  diagnostics_.set_source(&source);
  const std::size_t errors = diagnostics_.error_count();
  module.ast = parse(source, diagnostics_);
  // Semantic checks on a tree that syntax errors cut short would mostly report their echoes.
  if (diagnostics_.error_count() == errors) {
    module.checked = check(module.ast, overrides, diagnostics_);
    for (const ast::Import& i : module.ast.imports) import(module, i);
    for (std::size_t i = 0; i < module.ast.rules.size(); ++i) {
      const ast::Rule& r = module.ast.rules[i];
      module.rules.push_back({&r, module.checked.rule_scopes[i].get(), &source, r.name.pos});
      diagnostics_.defined(r.name.text, NameKind::rule, {&source, r.name.pos}, rule_detail(r, module.ast.expectations));
    }
    diagnostics_.set_source(&source);
    check_rule_set(module);
    check_expectations(module);
  }
  module.failed |= diagnostics_.error_count() != errors;
  loading_.pop_back();
  return module;
}

void Linker::import(Module& into, const ast::Import& import) {
  const Source& importer = *into.source;
  diagnostics_.set_source(&importer);
  const std::string path = importer.resolve(import.path);
  const std::filesystem::path identity = identity_of(path);
  for (std::size_t i = 0; i < loading_.size(); ++i)
    if (loading_[i] == identity) {
      std::string chain;
      for (const Source* s = &importer; s; s = s->importer()) chain.insert(0, s->name() + " imports ");
      diagnostics_.error(import.path_pos, fmt::format("import cycle: {}{}", chain, path));
      into.failed = true;
      return;
    }
  const Source* imported = nullptr;
  try {
    Source& kept = diagnostics_.keep(Source(path, read_(path)));
    kept.set_importer(&importer, import.pos);
    imported = &kept;
  } catch (const std::exception& e) {
    diagnostics_.error(import.path_pos, fmt::format("cannot import: {}", e.what()));
    into.failed = true;
    return;
  }

  const auto parameters = parameter_names(*imported);
  std::vector<ParamOverride> overrides;
  for (const ast::ImportArgument& a : import.arguments) {
    const bool known =
        !parameters || std::find(parameters->begin(), parameters->end(), a.name.text) != parameters->end();
    if (!known) report_unknown_argument(a.name, path, *parameters, diagnostics_);
    const std::size_t errors = diagnostics_.error_count();
    const auto value = check_constant(*a.value, *into.checked.globals, diagnostics_);
    if (!value && diagnostics_.error_count() == errors)
      diagnostics_.error(a.value->pos, fmt::format("the value of '{}' must be a constant: numbers, parameters, "
                                                   "+ - * / and sqrt",
                                                   a.name.text));
    if (known && value) overrides.push_back({a.name.text, *value});
  }

  Module& from = load(*imported, overrides);
  diagnostics_.set_source(&importer);
  for (const ast::ImportArgument& a : import.arguments)
    for (const ast::Param& p : from.ast.params)
      if (p.name.text == a.name.text)
        diagnostics_.used({&importer, a.name.pos}, a.name.text.size(), {imported, p.name.pos});
  into.failed |= from.failed;
  if (from.failed) return;
  for (const ast::Name& name : import.rules) {
    const VisibleRule* found = nullptr;
    for (const VisibleRule& r : from.rules)
      if (r.rule->name.text == name.text) found = &r;
    if (!found) {
      diagnostics_.error(name.pos,
                         fmt::format("{} has no rule '{}'{}", path, name.text,
                                     from.rules.empty() ? std::string(" (it has no rules)")
                                                        : fmt::format(" (its rules: {})", from.rule_names())));
      continue;
    }
    into.rules.push_back({found->rule, found->scope, found->source, name.pos});
    diagnostics_.used({&importer, name.pos}, name.text.size(), {found->source, found->rule->name.pos});
  }
}

// One rule per name; for each polygon size, the chain its unlabelled faces are offered: the
// guarded rules written before the fallback, then the fallback (the `default` rule, else the one
// rule without a guard); with no fallback, every guarded rule. Two fallbacks are an error.
void Linker::check_rule_set(Module& module) {
  if (module.failed) return;
  struct Size {
    const VisibleRule *first_default = nullptr, *first_unguarded = nullptr, *second_unguarded = nullptr;
    std::optional<std::uint32_t> fallback;
  };
  std::array<Size, kMaxFaceSize + 1> sizes;
  // A rule of too many corners is reported by the checker; it has no chain to be in.
  const auto fits = [](const VisibleRule& r) { return size_of(r) <= static_cast<std::size_t>(kMaxFaceSize); };
  for (std::uint32_t i = 0; i < module.rules.size(); ++i) {
    const VisibleRule& r = module.rules[i];
    if (!fits(r)) continue;
    Size& size = sizes[size_of(r)];
    if (r.rule->is_default && !size.first_default) {
      size.first_default = &r;
      size.fallback = i;
    }
    if (guarded(r)) continue;
    if (!size.first_unguarded && !size.first_default) size.fallback = i;
    if (!size.first_unguarded)
      size.first_unguarded = &r;
    else if (!size.second_unguarded)
      size.second_unguarded = &r;
  }
  // In the order written, so that the messages follow the file.
  for (std::size_t i = 0; i < module.rules.size(); ++i) {
    const VisibleRule& b = module.rules[i];
    const VisibleRule* a = nullptr;
    for (std::size_t j = 0; j < i && !a; ++j)
      if (module.rules[j].rule->name.text == b.rule->name.text) a = &module.rules[j];
    if (a) {
      diagnostics_.error(b.use, fmt::format("rule {} is already defined", b.rule->name.text));
      diagnostics_.note(a->use, fmt::format("rule {} was defined here", a->rule->name.text));
      continue;
    }
    if (!fits(b)) continue;
    const Size& size = sizes[size_of(b)];
    if (b.rule->is_default && size.first_default != &b) {
      diagnostics_.error(b.use,
                         fmt::format("rule {} is a second default rule {}; rule {} is the default", b.rule->name.text,
                                     of_size(size_of(b)), size.first_default->rule->name.text));
      diagnostics_.note(size.first_default->use,
                        fmt::format("rule {} was marked default here", size.first_default->rule->name.text));
    } else if (&b == size.second_unguarded && !size.first_default) {
      diagnostics_.error(b.use, fmt::format("rule {} {}, like rule {}: which of them takes the {}?", b.rule->name.text,
                                            unguarded(size_of(b)), size.first_unguarded->rule->name.text,
                                            polygons(size_of(b))));
      diagnostics_.note(size.first_unguarded->use, fmt::format("rule {} was defined here; mark one `default`, or give "
                                                               "one a guard: when CONDITION",
                                                               size.first_unguarded->rule->name.text));
    }
  }
  for (std::uint32_t i = 0; i < module.rules.size(); ++i) {
    const VisibleRule& r = module.rules[i];
    if (!fits(r)) continue;
    auto& chain = module.chains[size_of(r)];
    const std::optional<std::uint32_t> fallback = sizes[size_of(r)].fallback;
    // Past the fallback, rules are reached only by label.
    if (!chain.empty() && chain.back() == fallback) continue;
    if (fallback == i || guarded(r)) chain.push_back(i);
  }
  check_labels(module);
}

// A label names a rule of this file's set (its own or imported) that takes faces of the child's
// size. An imported rule's labels were checked in its own file; here they must still find their
// rule, by name, among the rules this file has.
void Linker::check_labels(Module& module) {
  for (const VisibleRule& r : module.rules) {
    const bool own = r.source == module.source;
    for_each_face(r.rule->body, [&](const ast::FaceDecl& face) {
      if (face.target.kind != ast::FaceTarget::Kind::rule) return;
      const ast::Name& label = face.target.label;
      const VisibleRule* target = find_rule(module.rules, label.text);
      if (target && own)
        diagnostics_.used({r.source, label.pos}, label.text.size(), {target->source, target->rule->name.pos});
      if (!target && own) {
        std::vector<std::string> names = {"keep", "drop"};
        for (const VisibleRule& v : module.rules) names.push_back(v.rule->name.text);
        const std::optional<std::string> meant = nearest_name(label.text, names);
        diagnostics_.error(label.pos, fmt::format("there is no rule '{}' to send the face to{} (the rules: {}; or "
                                                  "-> keep, -> drop)",
                                                  label.text, meant ? fmt::format("; did you mean '{}'?", *meant) : "",
                                                  module.rule_names()));
        if (meant)
          diagnostics_.fix(
              {fmt::format("change '{}' to '{}'", label.text, *meant), label.pos, label.text.size(), *meant});
      } else if (!target) {
        diagnostics_.error(r.use,
                           fmt::format("rule {} sends faces to rule {} (line {} of {}), which this file does not "
                                       "have: import {} too",
                                       r.rule->name.text, label.text, label.pos.line, r.source->name(), label.text));
      } else if (!r.rule->any_polygon && !takes_size(*target->rule, face.corners.size())) {
        // A rule for any polygon's faces have their size only once unrolled: the compiler checks them.
        const std::string message = fmt::format("rule {} takes {}-gons; this face has {} corners", label.text,
                                                size_of(*target), face.corners.size());
        if (own)
          diagnostics_.error(label.pos, message);
        else
          diagnostics_.error(r.use, fmt::format("rule {} sends faces to rule {}, but {}", r.rule->name.text, label.text,
                                                message));
        diagnostics_.note(target->use, fmt::format("rule {} was defined here", label.text));
      }
    });
  }
}

// A rule no chain holds and no label names would never run: most likely a second rule of a size
// whose first takes every face.
void Linker::warn_unreached(const Module& module) {
  std::vector<bool> reached(module.rules.size(), false);
  for (const auto& chain : module.chains)
    for (std::uint32_t i : chain) reached[i] = true;
  for (const VisibleRule& r : module.rules)
    for_each_face(r.rule->body, [&](const ast::FaceDecl& face) {
      if (face.target.kind != ast::FaceTarget::Kind::rule) return;
      for (std::size_t i = 0; i < module.rules.size(); ++i)
        if (module.rules[i].rule->name.text == face.target.label.text) reached[i] = true;
    });
  for (std::size_t i = 0; i < module.rules.size(); ++i) {
    if (reached[i]) continue;
    const VisibleRule& r = module.rules[i];
    const VisibleRule& first = module.rules[module.chains[size_of(r)].back()];
    diagnostics_.warning(r.use, fmt::format("rule {} is never reached: rule {} takes the {} before it, and no face "
                                            "is sent to it (-> {})",
                                            r.rule->name.text, first.rule->name.text, polygons(size_of(r)),
                                            r.rule->name.text));
  }
}

void Linker::check_expectations(Module& module) {
  std::vector<std::string> names;
  for (const VisibleRule& r : module.rules) names.push_back(r.rule->name.text);
  for (const ast::Expectation& block : module.ast.expectations) {
    // A rule that failed to import is already reported; expectations of it would only echo that.
    if (module.failed && block.of_rule) continue;
    auto expectation = check_expectation(block, names, diagnostics_);
    if (!expectation) continue;
    if (block.of_rule) {
      // A `<P...>` rule is applied to a face of the size written; a rule of one size, to its own.
      const ast::Rule& rule = *module.rules[expectation->rule].rule;
      const int size = static_cast<int>(rule.corners.size());
      if (rule.any_polygon && expectation->size == 0) {
        diagnostics_.error(block.rule.pos, fmt::format("rule {} is for any polygon: say which size to apply it to, "
                                                       "e.g. expect rule {} <6> {{ ... }} for a hexagon",
                                                       block.rule.text, block.rule.text));
        continue;
      }
      if (!rule.any_polygon && expectation->size != 0 && expectation->size != size) {
        diagnostics_.error(block.size_pos, fmt::format("rule {} takes {}; it cannot be applied to a face of {} corners",
                                                       block.rule.text, size_name(size), expectation->size));
        continue;
      }
      if (expectation->size == 0) expectation->size = size;
    }
    if (block.of_rule) {
      const VisibleRule& expected = module.rules[expectation->rule];
      diagnostics_.used({module.source, block.rule.pos}, block.rule.text.size(),
                        {expected.source, expected.rule->name.pos});
    }
    if (block.of_rule)
      module.rule_expectations.emplace_back(module.rules[expectation->rule].rule, std::move(*expectation));
    else
      module.generation_expectations.push_back(std::move(*expectation));
  }
}

}  // namespace anygeo
