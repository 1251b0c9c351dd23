// The one path from a program to a sink: start faces and their frames, the face limit, the
// scheduler over the VM (or a caller's kernel), statistics beside the output, progress and
// cancellation. Rule files, facades, contact sheets and checks all run through run_state.
#include "api/runner_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "api/program_state.hpp"
#include "runtime/face_path.hpp"
#include "runtime/placement.hpp"
#include "runtime/placing_sink.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/sink_pair.hpp"
#include "runtime/vm.hpp"

namespace anygeo {
namespace {

ExpanderFactory expanders(const Subdivision& subdivision, const KernelFactory& kernel) {
  if (kernel) return [&subdivision, kernel] { return kernel(subdivision); };
  return [&subdivision] { return std::make_unique<Vm>(subdivision); };
}

// The settings' start faces moved into the frames they are subdivided in, and the placement that
// takes each one's descendants back into the world (none when nothing moves).
std::vector<Placement> place_start(Subdivision& subdivision, RunSettings& settings) {
  if (settings.start) {
    subdivision.start = std::move(*settings.start);  // a mesh's faces may be millions: moved, not copied
    settings.start.reset();
  }
  std::vector<Placement> placements;
  switch (settings.frame) {
    case StartFrame::world: break;
    case StartFrame::direction: {
      const Placement frame = direction_frame(settings.direction);
      for (Face& face : subdivision.start)
        for (auto& corner : face) corner = unturn(frame, corner);
      placements.assign(subdivision.start.size(), frame);
      break;
    }
    case StartFrame::face:
      for (Face& face : subdivision.start) {
        Face local;
        placements.push_back(face_frame(face, local));
        face = std::move(local);
      }
      break;
  }
  return placements;
}

PredictedCounts checked_last_generation(const Subdivision& subdivision, const std::vector<Face>& start,
                                        const RunSettings& settings) {
  if (settings.generations > kMaxRunGenerations)
    throw std::runtime_error(fmt::format("a run goes to generation {} at most", kMaxRunGenerations));
  const PredictedCounts last = predict_counts(subdivision, start, settings.generations, settings.unmatched).back();
  if (last.overflow || last.faces > settings.max_faces)
    throw FaceLimitError(fmt::format("generation {}", settings.generations), last.overflow ? ~Count(0) : last.faces,
                         settings.max_faces, !last.exact,
                         !last.exact && last.expected ? std::optional<double>(last.expected->faces) : std::nullopt);
  return last;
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
  const double estimate = share < kShareToEstimateFrom ? std::ceil(*expected) : std::ceil(static_cast<double>(done) / share);
  if (estimate >= static_cast<double>(bound)) return bound;
  return std::max(done, static_cast<std::uint64_t>(estimate));
}

}  // namespace

FaceLimitError::FaceLimitError(std::string subject, Count faces, std::uint64_t limit, bool bound,
                               std::optional<double> expected)
    : std::runtime_error(fmt::format("{} {} {} faces{}, more than the limit of {}", subject, bound ? "may have up to" : "has",
                                     faces == ~Count(0) ? std::string("more than 2^128") : to_string(faces, true),
                                     expected ? fmt::format(" (about {} by the mean over seeds)", about(*expected)) : "",
                                     to_string(limit, true))),
      subject(std::move(subject)),
      faces(faces),
      limit(limit),
      bound(bound),
      expected(expected) {}

Runner::State::State(Subdivision subdivision_, RunSettings settings_, std::vector<Placement> placements_,
                     int relabelled_, Renumbering renumbering_)
    : subdivision(std::move(subdivision_)),
      settings(std::move(settings_)),
      placements(std::move(placements_)),
      relabelled(relabelled_ < 0 ? settings.generations : relabelled_),
      renumbering(renumbering_) {
  const PredictedCounts last = checked_last_generation(subdivision, subdivision.start, settings);
  total = last.faces;
  exact = last.exact;
  if (last.expected) expected = last.expected->faces;
  scheduler = std::make_unique<Scheduler>(subdivision, expanders(subdivision, settings.kernel),
                                          RunOptions{settings.generations, settings.unmatched, settings.threads,
                                                     settings.units_per_task, settings.cancel, settings.part,
                                                     settings.seed});
}

RunReport run_state(Runner::State& state, Sink* output) {
  const RunSettings& settings = state.settings;
  if (!settings.statistics && !output) throw std::invalid_argument("a run without statistics needs a sink");
  StatsSink stats(state.subdivision, settings.generations, settings.measure);
  std::unique_ptr<PlacingSink> placing;
  if (output && !state.placements.empty()) {
    placing = std::make_unique<PlacingSink>(*output, state.placements, settings.generations, state.relabelled,
                                            state.renumbering);
    output = placing.get();
  }
  SinkPair sinks(stats, output);
  const auto begin = std::chrono::steady_clock::now();
  const auto total = static_cast<std::uint64_t>(state.total);
  const bool finished = state.scheduler->run(settings.statistics ? sinks : *output, [&](std::uint64_t done, double share) {
    if (settings.progress) settings.progress(done, estimated_total(done, share, total, state.exact, state.expected));
  });
  RunReport report;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (settings.statistics) report.generations = stats.results(state.scheduler->seconds_per_generation());
  report.cancelled = !finished;
  return report;
}

static std::unique_ptr<Runner::State> program_state(const Program& program, RunSettings settings) {
  Subdivision subdivision = program.subdivision();
  std::vector<Placement> placements = place_start(subdivision, settings);
  return std::make_unique<Runner::State>(std::move(subdivision), std::move(settings), std::move(placements), -1,
                                         Renumbering{});
}

Runner::Runner(const Program& program, RunSettings settings) : state_(program_state(program, std::move(settings))) {}
Runner::~Runner() = default;
RunReport Runner::run(Sink* output) { return run_state(*state_, output); }
Count Runner::faces() const { return state_->total; }
PartSlice Runner::slice() const { return state_->scheduler->slice(); }

static const std::vector<Face>& start_of(const Program& program, const RunSettings& settings) {
  return settings.start ? *settings.start : program.subdivision().start;
}

std::vector<PredictedCounts> predict(const Program& program, const RunSettings& settings) {
  return predict_counts(program.subdivision(), start_of(program, settings), settings.generations, settings.unmatched);
}

Count checked_faces(const Program& program, const RunSettings& settings) {
  return checked_last_generation(program.subdivision(), start_of(program, settings), settings).faces;
}

RunReport run(const Program& program, const RunSettings& settings, Sink* output) {
  return Runner(program, settings).run(output);
}

// A panel's subdivision with its start in its own frame, and the placement into the world.
static Subdivision panel_run(const Facade::State& facade, const FacadePanel& panel, std::vector<Placement>& placements) {
  Subdivision subdivision = *facade.plan.subdivisions[panel.subdivision];
  Placement placement;
  if (panel.mesh_face.empty()) {
    placement = panel_placement(panel.x, panel.y, panel.width, panel.height, panel.mirror, panel.rotate);
  } else {
    Face local;
    placement = face_frame(panel.mesh_face, local);
    subdivision.start = {local};
  }
  placements.assign(subdivision.start.size(), placement);
  return subdivision;
}

// Each panel's counts of its own generation.
static std::vector<PredictedCounts> panel_counts(const Facade& facade, const RunSettings& settings) {
  std::vector<PredictedCounts> out;
  for (const FacadePanel& p : facade.state().plan.panels) {
    std::vector<Placement> placements;
    out.push_back(predict_counts(panel_run(facade.state(), p, placements), p.generation, settings.unmatched).back());
  }
  return out;
}

// The facade's faces from its panels' counts; FaceLimitError past settings.max_faces.
static Count checked_faces(const std::vector<PredictedCounts>& panels, const RunSettings& settings) {
  Count total = 0;
  bool exact = true;
  std::optional<double> mean = 0.0;  // while every panel's faces have one
  for (const PredictedCounts& last : panels) {
    total += last.faces;
    exact &= last.exact;
    if (mean && last.expected) *mean += last.expected->faces;
    else mean.reset();
  }
  if (total > settings.max_faces)
    throw FaceLimitError("the facade", total, settings.max_faces, !exact, exact ? std::nullopt : mean);
  return total;
}

Count checked_faces(const Facade& facade, const RunSettings& settings) {
  return checked_faces(panel_counts(facade, settings), settings);
}

int facade_generation(const Facade& facade) {
  int last = 0;
  for (const FacadePanel& p : facade.state().plan.panels) last = std::max(last, p.generation);
  return last;
}

std::vector<FacadePanelInfo> facade_panels(const Facade& facade, const RunSettings& settings) {
  const FacadePlan& plan = facade.state().plan;
  const std::vector<PredictedCounts> counts = panel_counts(facade, settings);
  std::vector<FacadePanelInfo> out;
  for (std::size_t i = 0; i < plan.panels.size(); ++i) {
    const FacadePanel& p = plan.panels[i];
    out.push_back({plan.subdivisions[p.subdivision]->source_name, p.generation, counts[i].faces, counts[i].corners,
                   counts[i].exact});
  }
  return out;
}

FacadeReport run(const Facade& facade, const RunSettings& settings, Sink* output) {
  const std::vector<PredictedCounts> counts = panel_counts(facade, settings);
  checked_faces(counts, settings);  // throws past the limit
  const Facade::State& state = facade.state();
  const int last = facade_generation(facade);
  FacadeReport report;
  // For progress, what the panels from i on will make: each one's mean where there is one (its
  // count where exact), else its bound.
  std::vector<double> to_come(state.plan.panels.size() + 1, 0.0);
  for (std::size_t i = state.plan.panels.size(); i-- > 0;)
    to_come[i] = to_come[i + 1] + (counts[i].expected ? std::ceil(counts[i].expected->faces)
                                                      : static_cast<double>(counts[i].faces));
  std::uint64_t done_before = 0;
  for (std::size_t i = 0; i < state.plan.panels.size() && !report.cancelled; ++i) {
    const FacadePanel& p = state.plan.panels[i];
    std::vector<Placement> placements;
    Subdivision subdivision = panel_run(state, p, placements);
    RunSettings panel = settings;
    panel.max_faces = std::numeric_limits<std::uint64_t>::max();
    panel.generations = p.generation;
    // Each panel draws its own chances: panels of one rule file are not copies of each other.
    panel.seed = path_step(settings.seed, static_cast<std::uint64_t>(i));
    panel.measure = false;
    panel.progress = [&](std::uint64_t done, std::uint64_t panel_total) {
      if (settings.progress)
        settings.progress(done_before + done, done_before + panel_total + static_cast<std::uint64_t>(to_come[i + 1]));
    };
    Runner::State runner(std::move(subdivision), std::move(panel), std::move(placements), last,
                         Renumbering{state.rule_offsets[p.subdivision], static_cast<std::int64_t>(i),
                                     state.materials.empty() ? nullptr : &state.material_maps[p.subdivision]});
    const RunReport r = run_state(runner, output);
    const GenerationStats& g = r.generations.back();
    for (int s = 0; s <= kMaxFaceSize; ++s) report.faces_by_size[s] += g.faces_by_size[s];
    report.faces += g.faces;
    report.seconds += r.seconds;
    report.cancelled = r.cancelled;
    done_before += g.faces;
  }
  return report;
}

}  // namespace anygeo
