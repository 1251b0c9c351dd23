// The pipeline every run in api/ goes through, below the public entry points. Private to api/.
#pragma once

#include <vector>

#include "api/anygeo.hpp"
#include "runtime/placement.hpp"
#include "runtime/placing_sink.hpp"

namespace anygeo {

// Where a run's faces go: the output, through placements into the world when there are any
// (indexed by root), labelled as generation `relabelled` (-1: their own) with makers renumbered.
struct Destination {
  Sink* output = nullptr;
  const std::vector<Placement>& placements;
  int relabelled = -1;
  Renumbering renumbering{};
};

// Runs `subdivision` for settings.generations (its start as given: no frames, no face limit);
// `total` is the last generation's face count, for progress.
RunReport run_subdivision(const Subdivision& subdivision, const RunSettings& settings, const Destination& destination,
                          Count total);

}  // namespace anygeo
