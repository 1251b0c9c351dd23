#include "compiler/specialisation.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>

#include "compiler/checker.hpp"
#include "compiler/lowering.hpp"
#include "compiler/unrolling.hpp"

namespace anygeo {
namespace {

// One size of one rule: its program when it checks without error, and what checking it reported.
struct Specialisation {
  std::optional<RuleProgram> program;
  std::vector<Diagnostic> diagnostics;
  bool never_runs = false;  // its guard is false at this size
};

class Specialiser {
 public:
  Specialiser(const LinkedSubdivision& linked, Subdivision& out, Diagnostics& diagnostics)
      : linked_(linked),
        out_(out),
        diagnostics_(diagnostics),
        chain_(linked.rules_for_size[0]),
        program_of_(linked.rules.size(), -1) {
    for (std::size_t i = 0; i < linked.rules.size(); ++i) index_of_[linked.rules[i].rule->name.text] = i;
    names_.rule = [this](const std::string& label, std::size_t size) { return request(index_of_.at(label), size); };
    for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s) fixed_[s] = !linked.rules_for_size[s].empty();
  }

  void run() {
    for (std::size_t i = 0; i < linked_.rules.size(); ++i) {
      const LinkedRule& r = linked_.rules[i];
      if (r.rule->any_polygon) continue;
      program_of_[i] = static_cast<int>(out_.rules.size());
      RuleProgram& p = out_.rules.emplace_back(lower_rule(*r.rule, *r.scope, names_));
      p.id = static_cast<std::uint32_t>(program_of_[i]);
      p.source_rule = static_cast<std::uint32_t>(i);
      p.source_name = r.source->name();
    }
    for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s)
      for (std::uint32_t i : linked_.rules_for_size[s])
        out_.rules_for_size[s].push_back(static_cast<std::uint32_t>(program_of_[i]));
    if (!chain_.empty()) {
      const std::array<bool, kMaxFaceSize + 1> reached = reach();
      for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s)
        if (!fixed_[s])
          for (std::size_t r : chain_) {
            const Specialisation& sp = at(r, s);
            // An unreached size is taken only if it compiles: a mesh's faces may have it, or not.
            if (reached[s] || sp.program) take(r, s);
          }
    }
    // A label's specialisation is made whatever the size's rules, and may label others in turn.
    for (std::size_t k = 0; k < requests_.size(); ++k) {
      const auto [rule, size] = requests_[k];
      if (linked_.rules[rule].rule->any_polygon) take(rule, size);
    }
    warn_of_rules_that_never_run();
    // An expectation's size is made whatever the faces take: it says what the rule makes of one.
    for (const Expectation& e : linked_.expectations)
      if (e.rule >= 0 && linked_.rules[static_cast<std::size_t>(e.rule)].rule->any_polygon)
        report(at(static_cast<std::size_t>(e.rule), e.size).diagnostics);
    append();
    out_.materials = std::move(names_.materials);
    for (Expectation e : linked_.expectations) {
      if (e.rule >= 0) {
        const auto rule = static_cast<std::size_t>(e.rule);
        if (!linked_.rules[rule].rule->any_polygon)
          e.rule = program_of_[rule];
        else if (auto it = id_.find({rule, e.size}); it != id_.end())
          e.rule = static_cast<int>(it->second);
        else
          continue;  // the size's specialisation does not compile, and has said why
      }
      out_.expectations.push_back(std::move(e));
    }
  }

 private:
  // A label's target until every program has its index: a place in requests_.
  std::uint32_t request(std::size_t rule, std::size_t size) {
    const auto [it, fresh] =
        request_of_.try_emplace({rule, static_cast<int>(size)}, static_cast<std::uint32_t>(requests_.size()));
    if (fresh) requests_.emplace_back(rule, static_cast<int>(size));
    return it->second;
  }

  Specialisation& at(std::size_t rule, int size) {
    auto [it, inserted] = specialisations_.try_emplace({rule, size});
    if (!inserted) return it->second;
    const LinkedRule& r = linked_.rules[rule];
    const ast::Rule unrolled = unroll(*r.rule, size);
    Diagnostics trial(r.source);
    trial.record_names(diagnostics_.names());
    const std::unique_ptr<Scope> scope = check_rule(unrolled, *r.scope, trial);
    check_label_sizes(unrolled, trial);
    it->second.diagnostics = trial.entries();
    it->second.never_runs = never_runs(unrolled, *scope);
    if (!trial.has_errors()) {
      RuleProgram p = lower_rule(unrolled, *scope, names_);
      p.any_polygon = true;
      p.source_rule = static_cast<std::uint32_t>(rule);
      p.source_name = r.source->name();
      it->second.program = std::move(p);
    }
    return it->second;
  }

  // A face's size is known only once its rule is unrolled; a label's fixed-size rule must take it.
  void check_label_sizes(const ast::Rule& unrolled, Diagnostics& trial) const {
    for (const ast::Statement& st : unrolled.body) {
      const auto* face = std::get_if<ast::FaceDecl>(&st);
      if (!face || face->target.kind != ast::FaceTarget::Kind::rule) continue;
      const LinkedRule& target = linked_.rules[index_of_.at(face->target.label.text)];
      if (target.rule->any_polygon || target.rule->corners.size() == face->corners.size()) continue;
      trial.error(face->target.label.pos,
                  fmt::format("rule {} takes {}-gons; this face has {} corners (in rule {} for {} corners)",
                              face->target.label.text, target.rule->corners.size(), face->corners.size(),
                              unrolled.name.text, unrolled.corners.size()));
    }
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

  // A size the rule takes: its specialisation's diagnostics are the file's.
  void take(std::size_t rule, int size) {
    report(at(rule, size).diagnostics);
    taken_.insert({rule, size});
  }

  void warn_of_rules_that_never_run() {
    for (std::size_t r = 0; r < linked_.rules.size(); ++r) {
      const auto first = taken_.lower_bound({r, 0}), last = taken_.lower_bound({r + 1, 0});
      const bool never = first != last && std::all_of(first, last, [&](const std::pair<std::size_t, int>& t) {
                           return specialisations_.at(t).never_runs;
                         });
      if (!never) continue;
      diagnostics_.set_source(linked_.rules[r].source);
      diagnostics_.warning(linked_.rules[r].rule->name.pos, never_runs_message(*linked_.rules[r].rule));
    }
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
      for (const Fix& f : d.fixes) diagnostics_.fix(f);
    }
  }

  // After the fixed-size rules, rule by rule, size by size; each size's chain offered the faces
  // of its size; then each label's target is the program's index.
  void append() {
    for (std::size_t r = 0; r < linked_.rules.size(); ++r)
      for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s) {
        auto it = specialisations_.find({r, s});
        if (it == specialisations_.end() || !it->second.program) continue;
        id_[{r, s}] = it->second.program->id = static_cast<std::uint32_t>(out_.rules.size());
        out_.rules.push_back(std::move(*it->second.program));
      }
    for (int s = kMinFaceSize; s <= kMaxFaceSize; ++s)
      if (!fixed_[s])
        for (std::size_t r : chain_)
          if (auto it = id_.find({r, s}); it != id_.end()) out_.rules_for_size[s].push_back(it->second);
    for (RuleProgram& p : out_.rules)
      for (Child& c : p.children) {
        if (c.target == kBySize || c.target == kKept) continue;
        const auto [rule, size] = requests_[c.target];
        // A label's specialisation that does not compile has reported its errors.
        if (!linked_.rules[rule].rule->any_polygon)
          c.target = static_cast<std::uint32_t>(program_of_[rule]);
        else if (auto it = id_.find({rule, size}); it != id_.end())
          c.target = it->second;
      }
  }

  const LinkedSubdivision& linked_;
  Subdivision& out_;
  Diagnostics& diagnostics_;
  // The `<P...>` rules that take faces by size, in the order offered (indices into linked_.rules).
  const std::vector<std::uint32_t>& chain_;
  std::vector<int> program_of_;  // a fixed-size rule's index in out_.rules
  std::unordered_map<std::string, std::size_t> index_of_;
  ChildNames names_;
  std::vector<std::pair<std::size_t, int>> requests_;  // (rule, size) of each label target met
  std::map<std::pair<std::size_t, int>, std::uint32_t> request_of_;
  std::array<bool, kMaxFaceSize + 1> fixed_{};
  std::map<std::pair<std::size_t, int>, Specialisation> specialisations_;
  std::set<std::tuple<const Source*, std::size_t, Severity>> reported_;
  std::map<std::pair<std::size_t, int>, std::uint32_t> id_;  // (rule, size): its program, once appended
  std::set<std::pair<std::size_t, int>> taken_;              // (rule, size) of the specialisations taken
};

}  // namespace

void lower_rules(const LinkedSubdivision& linked, Subdivision& out, Diagnostics& diagnostics) {
  const Source* source = diagnostics.source();
  Specialiser(linked, out, diagnostics).run();
  diagnostics.set_source(source);
}

}  // namespace anygeo
