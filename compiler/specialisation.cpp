#include "compiler/specialisation.hpp"

#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "compiler/checker.hpp"
#include "compiler/lowering.hpp"
#include "compiler/unrolling.hpp"

namespace anygeo {
namespace {

// One size of one rule: its program when it checks without error, and what checking it reported.
struct Specialisation {
  std::optional<RuleProgram> program;
  std::vector<Diagnostic> diagnostics;
};

class Specialiser {
 public:
  Specialiser(const LinkedSubdivision& linked, Subdivision& out, Diagnostics& diagnostics)
      : linked_(linked), out_(out), diagnostics_(diagnostics) {
    for (std::size_t i = 0; i < linked.rules.size() && chain_.empty(); ++i)
      if (linked.rules[i].rule->any_polygon) chain_.push_back(i);
    for (int s = 0; s <= kMaxFaceSize; ++s) fixed_[s] = !out.rules_for_size[s].empty();
  }

  void run() {
    if (chain_.empty()) return;
    const std::array<bool, kMaxFaceSize + 1> reached = reach();
    for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s)
      if (!fixed_[s])
        for (std::size_t r : chain_) {
          const Specialisation& sp = at(r, s);
          // An unreached size is taken only if it compiles: a mesh's faces may have it, or not.
          if (reached[s] || sp.program) report(sp.diagnostics);
        }
    append();
  }

 private:
  Specialisation& at(std::size_t rule, int size) {
    auto [it, inserted] = specialisations_.try_emplace({rule, size});
    if (!inserted) return it->second;
    const LinkedRule& r = linked_.rules[rule];
    const ast::Rule unrolled = unroll(*r.rule, size);
    Diagnostics trial(r.source);
    const std::unique_ptr<Scope> scope = check_rule(unrolled, *r.scope, trial);
    it->second.diagnostics = trial.entries();
    if (!trial.has_errors()) {
      RuleProgram p = lower_rule(unrolled, *scope);
      p.any_polygon = true;
      p.source_rule = static_cast<std::uint32_t>(rule);
      p.source_name = r.source->name();
      it->second.program = std::move(p);
    }
    return it->second;
  }

  // The sizes the start shape's faces have, and their children's, generation after generation,
  // whichever rule of a size runs.
  std::array<bool, kMaxFaceSize + 1> reach() {
    std::array<bool, kMaxFaceSize + 1> reached{};
    std::vector<int> pending;
    const auto reach_size = [&](std::size_t s) {
      if (s >= static_cast<std::size_t>(kMinFaceSize) && s <= static_cast<std::size_t>(kMaxFaceSize) && !reached[s]) {
        reached[s] = true;
        pending.push_back(static_cast<int>(s));
      }
    };
    const auto reach_children = [&](const RuleProgram& p) {
      for (int c = 0; c <= kMaxFaceSize; ++c)
        if (p.children_by_size[c]) reach_size(static_cast<std::size_t>(c));
    };
    for (const Face& f : out_.start) reach_size(f.size());
    while (!pending.empty()) {
      const int s = pending.back();
      pending.pop_back();
      if (fixed_[s]) {
        for (std::uint32_t p : out_.rules_for_size[s]) reach_children(out_.rules[p]);
        continue;
      }
      for (std::size_t r : chain_)
        if (const Specialisation& sp = at(r, s); sp.program) reach_children(*sp.program);
    }
    return reached;
  }

  // Once per place and kind, however many sizes say it; a note goes with what it annotates.
  void report(const std::vector<Diagnostic>& list) {
    bool annotated_reported = false;
    for (const Diagnostic& d : list) {
      if (d.severity == Severity::note) {
        if (!annotated_reported) continue;
      } else {
        annotated_reported = reported_.insert({d.source, d.pos.byte, d.severity}).second;
        if (!annotated_reported) continue;
      }
      diagnostics_.set_source(d.source);
      if (d.severity == Severity::error) diagnostics_.error(d.pos, d.message);
      if (d.severity == Severity::warning) diagnostics_.warning(d.pos, d.message);
      if (d.severity == Severity::note) diagnostics_.note(d.pos, d.message);
    }
  }

  // After the fixed-size rules, rule by rule, size by size, each offered the faces of its size.
  void append() {
    for (std::size_t r : chain_)
      for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s) {
        auto it = specialisations_.find({r, s});
        if (it == specialisations_.end() || !it->second.program) continue;
        const auto id = static_cast<std::uint32_t>(out_.rules.size());
        it->second.program->id = id;
        out_.rules.push_back(std::move(*it->second.program));
        out_.rules_for_size[s].push_back(id);
      }
  }

  const LinkedSubdivision& linked_;
  Subdivision& out_;
  Diagnostics& diagnostics_;
  // The `<P...>` rules that take faces by size, in order (indices into linked_.rules): the first
  // of them, as the seed has one rule per size. Every program is one of at most one rule per size,
  // which the statistics' arrays by maker (runtime/stats.hpp) rely on.
  std::vector<std::size_t> chain_;
  std::array<bool, kMaxFaceSize + 1> fixed_{};
  std::map<std::pair<std::size_t, int>, Specialisation> specialisations_;
  std::set<std::tuple<const Source*, std::size_t, Severity>> reported_;
};

}  // namespace

void specialise_any_polygon_rules(const LinkedSubdivision& linked, Subdivision& out, Diagnostics& diagnostics) {
  const Source* source = diagnostics.source();
  Specialiser(linked, out, diagnostics).run();
  diagnostics.set_source(source);
}

}  // namespace anygeo
