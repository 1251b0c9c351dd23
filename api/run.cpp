// The one path from a program to a sink: start faces and their frames, the face limit, the
// scheduler over the VM (or a caller's kernel), statistics beside the output, progress and
// cancellation. Rule files, facades, contact sheets and checks all run through run_subdivision.
#include "api/run_subdivision.hpp"

#include <fmt/format.h>

#include <chrono>

#include "api/program_state.hpp"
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
std::vector<Placement> place_start(Subdivision& subdivision, const RunSettings& settings) {
  if (settings.start) subdivision.start = *settings.start;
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

Count checked_last_generation(const Subdivision& subdivision, const RunSettings& settings) {
  if (settings.generations > kMaxRunGenerations)
    throw std::runtime_error(fmt::format("a run goes to generation {} at most", kMaxRunGenerations));
  const PredictedCounts last = predict_counts(subdivision, settings.generations, settings.unmatched).back();
  if (last.overflow || last.faces > settings.max_faces)
    throw FaceLimitError(fmt::format("generation {}", settings.generations),
                         last.overflow ? ~Count(0) : last.faces, settings.max_faces);
  return last.faces;
}

}  // namespace

FaceLimitError::FaceLimitError(std::string subject, Count faces, std::uint64_t limit)
    : std::runtime_error(fmt::format("{} has {} faces, more than the limit of {}", subject,
                                     faces == ~Count(0) ? std::string("more than 2^128") : to_string(faces, true),
                                     to_string(limit, true))),
      subject(std::move(subject)),
      faces(faces),
      limit(limit) {}

RunReport run_subdivision(const Subdivision& subdivision, const RunSettings& settings, const Destination& destination,
                          Count total) {
  Scheduler scheduler(subdivision, expanders(subdivision, settings.kernel),
                      RunOptions{settings.generations, settings.unmatched, settings.threads, settings.units_per_task,
                                 settings.cancel});
  StatsSink stats(subdivision, settings.generations, settings.unmatched, settings.measure);
  Sink* output = destination.output;
  std::unique_ptr<PlacingSink> placing;
  if (output && !destination.placements.empty()) {
    placing = std::make_unique<PlacingSink>(*output, destination.placements, settings.generations,
                                            destination.relabelled < 0 ? settings.generations : destination.relabelled,
                                            destination.renumbering);
    output = placing.get();
  }
  SinkPair sinks(stats, output);
  const auto begin = std::chrono::steady_clock::now();
  const auto total_faces = static_cast<std::uint64_t>(total);
  const bool finished = scheduler.run(sinks, [&](std::uint64_t done) {
    if (settings.progress) settings.progress(done, total_faces);
  });
  RunReport report;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  report.generations = stats.results(scheduler.seconds_per_generation());
  report.cancelled = !finished;
  return report;
}

std::vector<PredictedCounts> predict(const Program& program, const RunSettings& settings) {
  Subdivision subdivision = program.subdivision();
  if (settings.start) subdivision.start = *settings.start;
  return predict_counts(subdivision, settings.generations, settings.unmatched);
}

Count checked_faces(const Program& program, const RunSettings& settings) {
  Subdivision subdivision = program.subdivision();
  if (settings.start) subdivision.start = *settings.start;
  return checked_last_generation(subdivision, settings);
}

RunReport run(const Program& program, const RunSettings& settings, Sink* output) {
  Subdivision subdivision = program.subdivision();
  const std::vector<Placement> placements = place_start(subdivision, settings);
  const Count total = checked_last_generation(subdivision, settings);
  return run_subdivision(subdivision, settings, Destination{output, placements}, total);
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

Count checked_faces(const Facade& facade, const RunSettings& settings) {
  Count total = 0;
  for (const FacadePanel& p : facade.state().plan.panels) {
    std::vector<Placement> placements;
    total += predict_counts(panel_run(facade.state(), p, placements), p.generation, settings.unmatched).back().faces;
  }
  if (total > settings.max_faces) throw FaceLimitError("the facade", total, settings.max_faces);
  return total;
}

int facade_generation(const Facade& facade) {
  int last = 0;
  for (const FacadePanel& p : facade.state().plan.panels) last = std::max(last, p.generation);
  return last;
}

FacadeReport run(const Facade& facade, const RunSettings& settings, Sink* output) {
  const Count total = checked_faces(facade, settings);
  const Facade::State& state = facade.state();
  const int last = facade_generation(facade);
  FacadeReport report;
  std::uint64_t done_before = 0;
  for (std::size_t i = 0; i < state.plan.panels.size() && !report.cancelled; ++i) {
    const FacadePanel& p = state.plan.panels[i];
    std::vector<Placement> placements;
    const Subdivision subdivision = panel_run(state, p, placements);
    RunSettings panel = settings;
    panel.generations = p.generation;
    panel.measure = false;
    panel.progress = [&](std::uint64_t done, std::uint64_t) {
      if (settings.progress) settings.progress(done_before + done, static_cast<std::uint64_t>(total));
    };
    const Destination destination{output, placements, last,
                                  Renumbering{state.rule_offsets[p.subdivision], static_cast<std::int64_t>(i)}};
    const RunReport r = run_subdivision(subdivision, panel, destination,
                                        predict_counts(subdivision, p.generation, settings.unmatched).back().faces);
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
