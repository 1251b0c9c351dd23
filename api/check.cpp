// `--check`: a rule file's `expect` blocks verified, as a test runner would. A rule block runs its
// rule once on a regular polygon of its size, straight through one stage (no scheduler); the
// generation blocks share one run to the deepest generation they name.
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/plan_state.hpp"
#include "compiler/diagnostics.hpp"
#include "io/scene.hpp"
#include "program/bytecode.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/face_geometry.hpp"
#include "runtime/face_path.hpp"
#include "runtime/sink_fan.hpp"
#include "runtime/stage_runner.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo {
namespace {

// Children's areas may differ from their parent's by float32 rounding, nothing more.
constexpr double kAreaTolerance = 1e-5;

// The regular polygon with edges of length 1 around the origin, corner A at the lower left: for
// four corners, the seed's start quad.
Face regular_polygon(int size) {
  const double radius = 0.5 / std::sin(std::numbers::pi / size);
  Face face;
  for (int k = 0; k < size; ++k) {
    const double angle = -std::numbers::pi / 2 - std::numbers::pi / size + 2 * std::numbers::pi * k / size;
    face.push_back({static_cast<float>(radius * std::cos(angle)), static_cast<float>(radius * std::sin(angle)), 0.0f});
  }
  return face;
}

std::string describe(const Expectation& e) {
  std::vector<std::string> items;
  for (const ExpectedCount& c : e.counts) {
    const std::string what = c.what == kCountAllFaces ? (c.value == 1 ? "face" : "faces")
                             : c.what == kCountNodes  ? (c.value == 1 ? "node" : "nodes")
                                                      : size_name(c.what, c.value);
    items.push_back(fmt::format("{} {}", c.value, what));
  }
  if (e.tiles) items.emplace_back("tiles");
  return fmt::format("{}", fmt::join(items, ", "));
}

// One block's verdict: the failures, each a diagnostic at the count it belies.
class Verdict {
 public:
  explicit Verdict(const Expectation& e) : expectation_(e), diagnostics_(e.source) {}
  void fail(SourcePos pos, std::string message) { diagnostics_.error(pos, std::move(message)); }

  ExpectationResult result(std::string label) const {
    return {std::move(label), describe(expectation_), diagnostics_.records(), diagnostics_.format()};
  }

  // Counts of faces by size, of all faces and of nodes, against what was made.
  void compare(const std::string& subject, const std::array<std::uint64_t, kMaxFaceSize + 1>& by_size,
               std::uint64_t nodes, const char* nodes_meaning) {
    std::uint64_t faces = 0;
    for (std::uint64_t n : by_size) faces += n;
    std::array<bool, kMaxFaceSize + 1> named{};
    for (const ExpectedCount& c : expectation_.counts) {
      if (c.what == kCountNodes) {
        if (nodes != c.value)
          fail(c.pos, fmt::format("{} {} {} nodes{}, not {}", subject, verb(), nodes, nodes_meaning, c.value));
      } else if (c.what == kCountAllFaces) {
        if (faces != c.value) fail(c.pos, fmt::format("{} {} {} faces, not {}", subject, verb(), faces, c.value));
      } else {
        named[c.what] = true;
        if (by_size[c.what] != c.value)
          fail(c.pos, fmt::format("{} {} {} {}, not {}", subject, verb(), by_size[c.what],
                                  size_name(c.what, by_size[c.what]), c.value));
      }
    }
    if (!expectation_.counts_sizes()) return;
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (by_size[size] && !named[size])
        fail(expectation_.pos, fmt::format("{} also {} {} {}, which this block does not name", subject, verb(),
                                           by_size[size], size_name(size, by_size[size])));
  }

 private:
  const char* verb() const { return expectation_.rule >= 0 ? "makes" : "has"; }
  const Expectation& expectation_;
  Diagnostics diagnostics_;
};

void check_tiling(const Expectation& e, const Face& parent, const Scene& children, Verdict& verdict) {
  const double parent_area = signed_area_xy(parent.data(), parent.size());
  double total = 0;
  for (std::size_t f = 0; f < children.face_count(); ++f) {
    const double area = signed_area_xy(&children.faces.positions[children.starts[f]], children.size(f));
    if (!std::isfinite(area) || area <= kAreaTolerance * parent_area) {
      verdict.fail(*e.tiles, fmt::format("child {} (a {}) {} on the regular {}: area {:.6g} of the parent's {:.6g}",
                                         f + 1, size_name(static_cast<int>(children.size(f)), 1),
                                         area < 0 ? "runs clockwise" : "is degenerate",
                                         size_name(static_cast<int>(parent.size()), 1), area, parent_area));
      return;
    }
    total += area;
  }
  if (std::abs(total - parent_area) > kAreaTolerance * parent_area)
    verdict.fail(*e.tiles, fmt::format("the children's areas add up to {:.6g} of the parent's area: they {} it",
                                       total / parent_area, total < parent_area ? "leave gaps in" : "overlap"));
}

// One application of the rule, on one face: a stage of one generation, no scheduler. The face is
// labelled for the rule and the guard taken off, so that the rule runs whatever its guard would say
// of a regular polygon and whichever rule faces of its size go to.
ExpectationResult check_rule(const Subdivision& file, const Expectation& e, std::uint64_t seed) {
  Subdivision subdivision = file;
  subdivision.rules[e.rule].guard_code.clear();
  subdivision.attributes.targets = true;  // the parent's label below must be read, whatever the file labels
  const RuleProgram& rule = subdivision.rules[e.rule];
  LooseFace parent{regular_polygon(rule.size)};
  parent.target = rule.id;
  parent.path = root_path(seed, 0);
  StageRunner runner(subdivision, subdivision.attributes, std::make_unique<Vm>(subdivision), Unmatched::keep, 1);
  StatsSink stats(subdivision, 1, false);
  SceneSink scene(1);
  // One part of the scene, handed over as the scheduler hands over a task's (runtime/sink.hpp).
  const std::unique_ptr<Sink> children_part = scene.sink().fork();
  SinkFan both({&stats, children_part.get()});
  runner.run(parent, 0, 1, both, true);
  scene.sink().sequence(*children_part);
  scene.sink().finish(*children_part);
  scene.sink().join(*children_part);
  const GenerationStats children = stats.results({}).back();

  // A `<P...>` rule is named with the size it was applied to, as its expectation writes it.
  const std::string name = rule.any_polygon ? fmt::format("{} <{}>", rule.name, rule.size) : rule.name;
  Verdict verdict(e);
  verdict.compare(fmt::format("rule {}", name), children.faces_by_size,
                  static_cast<std::uint64_t>(rule.nodes_per_application), " per application");
  if (children.non_finite)
    verdict.fail(e.pos, fmt::format("rule {} makes {} faces with NaN or infinite coordinates on a regular {}", name,
                                    children.non_finite, size_name(rule.size, 1)));
  if (e.tiles) check_tiling(e, parent.corners, scene.scene(), verdict);
  return verdict.result(fmt::format("rule {} ({})", name, rule.source_name));
}

}  // namespace

std::size_t CheckReport::passed() const {
  std::size_t n = 0;
  for (const ExpectationResult& r : results) n += r.passed();
  return n;
}

std::size_t CheckReport::failed() const { return results.size() - passed(); }

std::string CheckReport::text(const std::string& file) const {
  if (results.empty())
    return "  the file expects nothing: add 'expect rule NAME { ... }' or 'expect generation N { ... }'\n";
  std::string out;
  for (const ExpectationResult& r : results)
    out += fmt::format("  {:<4}  {}: {}\n{}", r.passed() ? "ok" : "FAIL", r.label, r.expected, r.failures_text);
  return out + fmt::format("{}: {} expectation{}, {} passed, {} failed\n", file, results.size(),
                           results.size() == 1 ? "" : "s", passed(), failed());
}

CheckReport check_expectations(const Program& program, std::uint64_t max_faces, int threads, std::uint64_t seed) {
  const Subdivision& subdivision = program.subdivision();
  RunSettings settings;
  settings.threads = threads;
  settings.seed = seed;
  settings.max_faces = max_faces;
  settings.measure = false;
  for (const Expectation& e : subdivision.expectations)
    if (e.rule < 0) settings.generations = std::max(settings.generations, e.generation);
  // Every generation named, not only the last: where faces are dropped, a middle one may be the largest.
  // The plan's counts, predicted once for the run too; a file may name a generation past the
  // deepest a run reaches, and its counts then come from predict(), so that the refusal names the
  // first generation too large, if any is.
  std::optional<Plan> planned;
  if (settings.generations <= kMaxRunGenerations) planned = plan(program, settings);
  const std::vector<PredictedCounts> counts = planned ? planned->counts_by_generation() : predict(program, settings);
  for (int g = 0; g <= settings.generations; ++g)
    if (auto refused = over_limit(fmt::format("generation {}", g), counts[g], max_faces)) throw *refused;
  if (!planned) planned = plan(program, settings);  // throws: no run goes past kMaxRunGenerations

  CheckReport report;
  for (const Expectation& e : subdivision.expectations)
    if (e.rule >= 0) report.results.push_back(check_rule(subdivision, e, seed));
  const RunReport run = execute(*planned);
  for (const Expectation& e : subdivision.expectations) {
    if (e.rule >= 0) continue;
    Verdict verdict(e);
    const GenerationStats& g = run.generations[e.generation];
    verdict.compare(fmt::format("generation {}", e.generation), g.faces_by_size, g.all_nodes, " (the seed's allNodes)");
    if (g.non_finite)
      verdict.fail(e.pos, fmt::format("generation {} has {} faces with NaN or infinite coordinates", e.generation,
                                      g.non_finite));
    report.results.push_back(verdict.result(fmt::format("generation {}", e.generation)));
  }
  return report;
}

}  // namespace anygeo
