// What a Plan holds, and the one function every run in api/ goes through. Private to api/.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "api/anygeo.hpp"
#include "runtime/placement.hpp"
#include "runtime/placing_sink.hpp"
#include "runtime/scheduler.hpp"

namespace anygeo {

// One subdivision's run, ready to go: its start in the frames it runs in, where its faces go in
// the world, its counts, and (from its first run on) a scheduler that keeps its buffers.
struct RunState {
  RunState(Subdivision subdivision, RunSettings settings, std::vector<Placement> placements, int relabelled,
           Renumbering renumbering);
  // The scheduler refers to the subdivision: the state stays where it was made.
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;
  Subdivision subdivision;
  RunSettings settings;
  std::vector<Placement> placements;  // by root; empty when nothing moves
  int relabelled;
  Renumbering renumbering;
  // Generations 0 .. max(generations, kMaxStageDepth): the run's, and the scheduler's for its stages.
  std::vector<PredictedCounts> counts;
  std::unique_ptr<Scheduler> scheduler;  // made by the first run

  const PredictedCounts& last() const { return counts[settings.generations]; }
  Scheduler& ready_scheduler();
};

struct Plan::State {
  std::string name;
  bool facade = false;
  RunSettings settings;
  int generation = 0;
  PredictedCounts last;  // a facade's: its panels' added up
  std::optional<FaceLimitError> refusal;
  std::vector<std::string> rule_names, materials;
  std::vector<FacadePanelInfo> panels;  // a facade's
  // One per rule file; one per panel of a facade, in the order they run.
  std::vector<std::unique_ptr<RunState>> runs;
  std::optional<Facade> facade_source;  // what the panels' renumbering points into
};

// The face limit: FaceLimitError of `subject` where the counts pass `limit`.
std::optional<FaceLimitError> over_limit(std::string subject, const PredictedCounts& counts, std::uint64_t limit);

// Every run goes through here. `output` may be null only where the settings gather statistics.
// `progress` is told the faces delivered and the estimated total of this run.
RunReport run_state(RunState& state, Sink* output);

}  // namespace anygeo
