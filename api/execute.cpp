// The one path from a plan to its outputs: the scheduler over the VM (or a caller's kernel),
// statistics beside the outputs, faces placed in the world, progress and cancellation. Rule
// files, facades, contact sheets and checks all run through run_state.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "api/plan_state.hpp"
#include "program/bytecode.hpp"
#include "runtime/sink_fan.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo {
namespace {

ExpanderFactory expanders(const Subdivision& subdivision, const KernelFactory& kernel) {
  if (kernel) return [&subdivision, kernel] { return kernel(subdivision); };
  return [&subdivision] { return std::make_unique<Vm>(subdivision); };
}

// Below this share of the run, the faces delivered say too little of the rest: a few units whose
// faces happened to stop early would make the estimate a small fraction of the truth.
constexpr double kShareToEstimateFrom = 0.1;

// What the last generation will come to, for progress: the count where it is exact; where it is a
// bound, the faces delivered over the share of the run that made them, between the two, and before
// that share says enough, the mean where there is one, else the bound.
std::uint64_t estimated_total(std::uint64_t done, double share, std::uint64_t bound, bool exact,
                              std::optional<double> expected) {
  if (exact) return bound;
  if (share < kShareToEstimateFrom && !expected) return bound;
  const double estimate =
      share < kShareToEstimateFrom ? std::ceil(*expected) : std::ceil(static_cast<double>(done) / share);
  if (estimate >= static_cast<double>(bound)) return bound;
  return std::max(done, static_cast<std::uint64_t>(estimate));
}

void add_last_generation(RunReport& report, const GenerationStats& last) {
  for (int s = 0; s <= kMaxFaceSize; ++s) report.faces_by_size[s] += last.faces_by_size[s];
  report.faces += last.faces;
}

// Each panel in turn, its faces placed in the world and labelled as the facade's generation, so
// that one file holds them all.
RunReport execute_facade(Plan::State& plan, Sink* output) {
  const RunSettings& settings = plan.settings;
  RunReport report;
  // For progress, what the panels from i on will make: each one's mean where there is one (its
  // count where exact), else its bound.
  std::vector<double> to_come(plan.runs.size() + 1, 0.0);
  for (std::size_t i = plan.runs.size(); i-- > 0;) {
    const PredictedCounts& last = plan.runs[i]->last();
    to_come[i] = to_come[i + 1] + (last.expected ? std::ceil(last.expected->faces) : static_cast<double>(last.faces));
  }
  std::uint64_t done_before = 0;
  for (std::size_t i = 0; i < plan.runs.size() && !report.cancelled; ++i) {
    RunState& panel = *plan.runs[i];
    panel.settings.progress = [&](std::uint64_t done, std::uint64_t panel_total) {
      if (settings.progress)
        settings.progress(done_before + done, done_before + panel_total + static_cast<std::uint64_t>(to_come[i + 1]));
    };
    const RunReport r = run_state(panel, output);
    panel.scheduler.reset();  // a facade of many panels keeps one panel's buffers at a time
    add_last_generation(report, r.generations.back());
    report.seconds += r.seconds;
    report.cancelled = r.cancelled;
    done_before += r.generations.back().faces;
  }
  return report;
}

}  // namespace

Scheduler& RunState::ready_scheduler() {
  if (!scheduler)
    scheduler =
        std::make_unique<Scheduler>(subdivision, expanders(subdivision, settings.kernel),
                                    RunOptions{settings.generations, settings.unmatched, settings.threads,
                                               settings.units_per_task, settings.cancel, settings.part, settings.seed},
                                    counts);
  return *scheduler;
}

RunReport run_state(RunState& state, Sink* output) {
  const RunSettings& settings = state.settings;
  if (!settings.statistics && !output) throw std::invalid_argument("a run without statistics needs a sink");
  StatsSink stats(state.subdivision, settings.generations, settings.measure);
  std::unique_ptr<PlacingSink> placing;
  if (output && !state.placements.empty()) {
    placing = std::make_unique<PlacingSink>(*output, state.placements, settings.generations, state.relabelled,
                                            state.renumbering);
    output = placing.get();
  }
  SinkFan fan({settings.statistics ? &stats : nullptr, output});
  Sink& sinks = fan.alone() ? *fan.alone() : fan;
  const PredictedCounts& last = state.last();
  const auto total = static_cast<std::uint64_t>(last.faces);
  const std::optional<double> expected = last.expected ? std::optional(last.expected->faces) : std::nullopt;
  const auto begin = std::chrono::steady_clock::now();
  const bool finished = state.ready_scheduler().run(sinks, [&](std::uint64_t done, double share) {
    if (settings.progress) settings.progress(done, estimated_total(done, share, total, last.exact, expected));
  });
  RunReport report;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (settings.statistics) {
    report.generations = stats.results(state.scheduler->seconds_per_generation());
    add_last_generation(report, report.generations.back());
  }
  report.cancelled = !finished;
  return report;
}

RunReport execute(Plan& plan, std::initializer_list<Sink*> outputs) {
  Plan::State& state = plan.state();
  if (state.refusal) throw *state.refusal;
  SinkFan fan(outputs);
  Sink* output = fan.empty() ? nullptr : fan.alone() ? fan.alone() : &fan;
  return state.facade ? execute_facade(state, output) : run_state(*state.runs.front(), output);
}

RunReport run(const Program& program, const RunSettings& settings, Sink* output) {
  Plan p = plan(program, settings);
  return execute(p, {output});
}

RunReport run(const Facade& facade, const RunSettings& settings, Sink* output) {
  Plan p = plan(facade, settings);
  return execute(p, {output});
}

}  // namespace anygeo
