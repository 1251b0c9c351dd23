// The state of a run, and the one function every run in api/ goes through. Private to api/.
#pragma once

#include <vector>

#include "api/anygeo.hpp"
#include "runtime/placement.hpp"
#include "runtime/placing_sink.hpp"
#include "runtime/scheduler.hpp"

namespace anygeo {

// A run ready to go: its subdivision with the start in the frames it runs in, where its faces go,
// and a scheduler that keeps its buffers from run to run.
struct Runner::State {
  State(Subdivision subdivision, RunSettings settings, std::vector<Placement> placements, int relabelled,
        Renumbering renumbering);
  // The scheduler refers to the subdivision: the state stays where it was made.
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  Subdivision subdivision;
  RunSettings settings;
  std::vector<Placement> placements;  // by root; empty when nothing moves
  int relabelled;
  Renumbering renumbering;
  Count total = 0;     // the last generation's faces
  bool exact = true;   // false: `total` is a bound (guards decide in the run)
  std::optional<double> expected;  // where chance alone decides: the mean over seeds of `total`
  std::unique_ptr<Scheduler> scheduler;
};

// Every run goes through here. `output` may be null only where the settings gather statistics.
RunReport run_state(Runner::State& state, Sink* output);

}  // namespace anygeo
