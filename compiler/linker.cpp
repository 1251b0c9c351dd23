#include "compiler/linker.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <ranges>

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
  std::vector<std::pair<const ast::Rule*, Expectation>> rule_expectations;
  std::vector<Expectation> generation_expectations;

  std::string rule_names() const {
    return fmt::format("{}", fmt::join(rules | std::views::transform([](const VisibleRule& r) { return r.rule->name.text; }),
                                       ", "));
  }
};

namespace {

std::filesystem::path identity_of(const std::string& path) {
  std::error_code error;
  const auto canonical = std::filesystem::weakly_canonical(path, error);
  return error ? std::filesystem::path(path).lexically_normal() : canonical;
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
  diagnostics.error(argument.pos, fmt::format("{} has no parameter '{}'{}", path, argument.text,
                                              names.empty() ? std::string(" (it declares none)")
                                                            : fmt::format(" (its parameters: {})", fmt::join(names, ", "))));
}

Linker::Linker(Diagnostics& diagnostics, SourceReader read) : diagnostics_(diagnostics), read_(std::move(read)) {}
Linker::~Linker() = default;

std::optional<LinkedSubdivision> Linker::link(const Source& main, const std::vector<ParamOverride>& overrides) {
  Module& module = load(main, overrides);
  diagnostics_.set_source(&main);
  if (module.rules.empty() && !module.failed)
    diagnostics_.error(SourcePos{0, 1, 1}, "the file has no rules; a subdivision needs at least one: rule NAME <A B C> { ... }");
  if (diagnostics_.has_errors()) return std::nullopt;

  LinkedSubdivision out;
  for (const VisibleRule& r : module.rules) out.rules.push_back({r.rule, r.scope, r.source});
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
  out.params = module.checked.params;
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
      for (const Source* s = &importer; s; s = s->importer()) chain = s->name() + " imports " + chain;
      diagnostics_.error(import.path_pos, fmt::format("import cycle: {}{}", chain, path));
      into.failed = true;
      return;
    }
  const Source* imported = nullptr;
  try {
    Source& kept = diagnostics_.keep(read_(path));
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
    const bool known = !parameters || std::find(parameters->begin(), parameters->end(), a.name.text) != parameters->end();
    if (!known) report_unknown_argument(a.name, path, *parameters, diagnostics_);
    const std::size_t errors = diagnostics_.error_count();
    const auto value = check_constant(*a.value, *into.checked.globals, diagnostics_);
    if (!value && diagnostics_.error_count() == errors)
      diagnostics_.error(a.value->pos, fmt::format("the value of '{}' must be a constant: numbers, parameters, "
                                                   "+ - * / and sqrt", a.name.text));
    if (known && value) overrides.push_back({a.name.text, *value});
  }

  Module& from = load(*imported, overrides);
  diagnostics_.set_source(&importer);
  into.failed |= from.failed;
  if (from.failed) return;
  for (const ast::Name& name : import.rules) {
    const VisibleRule* found = nullptr;
    for (const VisibleRule& r : from.rules)
      if (r.rule->name.text == name.text) found = &r;
    if (!found) {
      diagnostics_.error(name.pos, fmt::format("{} has no rule '{}'{}", path, name.text,
                                               from.rules.empty() ? std::string(" (it has no rules)")
                                                                  : fmt::format(" (its rules: {})", from.rule_names())));
      continue;
    }
    into.rules.push_back({found->rule, found->scope, found->source, name.pos});
  }
}

// A subdivision has one rule per polygon size, and one rule per name.
void Linker::check_rule_set(Module& module) {
  if (module.failed) return;
  for (std::size_t i = 0; i < module.rules.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const VisibleRule& a = module.rules[j];
      const VisibleRule& b = module.rules[i];
      if (a.rule->name.text == b.rule->name.text) {
        diagnostics_.error(b.use, fmt::format("rule {} is already defined", b.rule->name.text));
        diagnostics_.note(a.use, fmt::format("rule {} was defined here", a.rule->name.text));
        break;
      }
      // Rules for any polygon take by size only the sizes that no fixed-size rule takes.
      if (!a.rule->any_polygon && !b.rule->any_polygon && a.rule->corners.size() == b.rule->corners.size()) {
        diagnostics_.error(b.use, fmt::format("rule {} has {} corners, like rule {}: a subdivision has one rule "
                                              "per polygon size", b.rule->name.text, b.rule->corners.size(),
                                              a.rule->name.text));
        diagnostics_.note(a.use, fmt::format("rule {} was defined here", a.rule->name.text));
        break;
      }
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
    if (block.of_rule && module.rules[expectation->rule].rule->any_polygon) {
      diagnostics_.error(block.rule.pos, fmt::format("rule {} is for any polygon: what it makes depends on the size; "
                                                     "expect what a generation has instead, expect generation 1 {{ ... }}",
                                                     block.rule.text));
      continue;
    }
    if (block.of_rule)
      module.rule_expectations.emplace_back(module.rules[expectation->rule].rule, std::move(*expectation));
    else
      module.generation_expectations.push_back(std::move(*expectation));
  }
}

}  // namespace anygeo
