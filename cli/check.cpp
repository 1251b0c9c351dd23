#include "cli/check.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "compiler/diagnostics.hpp"
#include "io/scene.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/sink_pair.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo::cli {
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

// The shoelace formula over the face's projection on the xy plane: positive counter-clockwise.
double signed_area_xy(const std::array<float, 3>* corners, std::size_t size) {
  double twice = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % size];
    twice += static_cast<double>(a[0]) * b[1] - static_cast<double>(b[0]) * a[1];
  }
  return twice / 2;
}

std::string describe(const Expectation& e) {
  std::string out;
  for (const ExpectedCount& c : e.counts) {
    const std::string what = c.what == kCountAllFaces ? (c.value == 1 ? "face" : "faces")
                             : c.what == kCountNodes ? (c.value == 1 ? "node" : "nodes")
                                                     : size_name(c.what, c.value);
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", c.value, what);
  }
  if (e.tiles) out += out.empty() ? "tiles" : ", tiles";
  return out;
}

// One block's verdict: the failures, each a diagnostic at the count it belies.
class Verdict {
 public:
  explicit Verdict(const Expectation& e) : expectation_(e), diagnostics_(e.source) {}
  void fail(SourcePos pos, std::string message) { diagnostics_.error(pos, std::move(message)); }
  bool passed() const { return !diagnostics_.has_errors(); }

  void print(const std::string& label) const {
    fmt::print("  {:<4}  {}: {}\n", passed() ? "ok" : "FAIL", label, describe(expectation_));
    if (!passed()) fmt::print("{}", diagnostics_.format());
  }

  // Counts of faces by size, of all faces and of nodes, against what was made.
  void compare(const std::string& subject, const std::array<std::uint64_t, kMaxFaceSize + 1>& by_size,
               std::uint64_t nodes, const char* nodes_meaning) {
    std::uint64_t faces = 0;
    for (std::uint64_t n : by_size) faces += n;
    std::array<bool, kMaxFaceSize + 1> named{};
    for (const ExpectedCount& c : expectation_.counts) {
      if (c.what == kCountNodes) {
        if (nodes != c.value) fail(c.pos, fmt::format("{} {} {} nodes{}, not {}", subject, verb(), nodes, nodes_meaning, c.value));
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
    const double area = signed_area_xy(&children.corners[children.starts[f]], children.size(f));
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

bool check_rule(const Subdivision& subdivision, const Expectation& e, int threads) {
  const RuleProgram& rule = subdivision.rules[e.rule];
  Subdivision once = subdivision;
  once.start = {regular_polygon(rule.size)};
  Scheduler scheduler(once, [&] { return std::make_unique<Vm>(once); }, RunOptions{1, Unmatched::keep, threads});
  StatsSink stats(once, 1, Unmatched::keep, false);
  SceneSink scene(1);
  SinkPair both(stats, &scene);
  scheduler.run(both);
  const auto generations = stats.results(scheduler.seconds_per_generation());

  Verdict verdict(e);
  verdict.compare(fmt::format("rule {}", rule.name), generations[1].faces_by_size,
                  static_cast<std::uint64_t>(rule.nodes_per_application), " per application");
  if (generations[1].non_finite)
    verdict.fail(e.pos, fmt::format("rule {} makes {} faces with NaN or infinite coordinates on a regular {}", rule.name,
                                    generations[1].non_finite, size_name(rule.size, 1)));
  if (e.tiles) check_tiling(e, once.start[0], scene.scene(), verdict);
  verdict.print(fmt::format("rule {} ({})", rule.name, rule.source_name));
  return verdict.passed();
}

int run_checks(const Subdivision& subdivision, std::uint64_t max_faces, int threads) {
  int last = 0;
  for (const Expectation& e : subdivision.expectations)
    if (e.rule < 0) last = std::max(last, e.generation);
  const auto predicted = predict_counts(subdivision, last, Unmatched::keep);
  for (int g = 0; g <= last; ++g)
    if (predicted[g].overflow || predicted[g].faces > max_faces) {
      fmt::print(stderr, "anygeo-run: generation {} has {} faces, more than --max-faces {}; raise it to check it\n", g,
                 predicted[g].overflow ? std::string("more than 2^128") : to_string(predicted[g].faces, true), max_faces);
      return 1;
    }

  int passed = 0, failed = 0;
  for (const Expectation& e : subdivision.expectations)
    if (e.rule >= 0) (check_rule(subdivision, e, threads) ? passed : failed)++;

  Scheduler scheduler(subdivision, [&] { return std::make_unique<Vm>(subdivision); },
                      RunOptions{last, Unmatched::keep, threads});
  StatsSink stats(subdivision, last, Unmatched::keep, false);
  scheduler.run(stats);
  const auto generations = stats.results(scheduler.seconds_per_generation());
  for (const Expectation& e : subdivision.expectations) {
    if (e.rule >= 0) continue;
    Verdict verdict(e);
    const GenerationStats& g = generations[e.generation];
    verdict.compare(fmt::format("generation {}", e.generation), g.faces_by_size, g.all_nodes, " (the seed's allNodes)");
    if (g.non_finite)
      verdict.fail(e.pos, fmt::format("generation {} has {} faces with NaN or infinite coordinates", e.generation,
                                      g.non_finite));
    verdict.print(fmt::format("generation {}", e.generation));
    (verdict.passed() ? passed : failed)++;
  }
  fmt::print("{}: {} expectation{}, {} passed, {} failed\n", subdivision.source_name, passed + failed,
             passed + failed == 1 ? "" : "s", passed, failed);
  return failed ? 1 : 0;
}

}  // namespace

int check_expectations(const Subdivision& subdivision, std::uint64_t max_faces, int threads) {
  fmt::print("{}\n", subdivision.source_name);
  if (subdivision.expectations.empty()) {
    fmt::print("  the file expects nothing: add 'expect rule NAME {{ ... }}' or 'expect generation N {{ ... }}'\n");
    return 1;
  }
  return run_checks(subdivision, max_faces, threads);
}

}  // namespace anygeo::cli
