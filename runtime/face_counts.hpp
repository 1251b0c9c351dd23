// Faces by size per generation, predicted without running: each rule's children make the counts
// a linear recurrence over states (a face's size, and where it goes next: by size, kept, or a
// labelled rule), count[g+1][s] = sum over t of count[g][t] * children(t -> s). Where a face's
// rule depends on its geometry (a guard on `area`, on `random`) the next state is not known, and
// the counts are upper bounds: by size, the most faces that a face's subtree can have, whichever
// of its possible rules (or its being unmatched) it takes in each generation. A 50/50 chance
// between two rules counts one rule's subtree, the larger, not both. Where only chance decides
// (guards on `random`, `generation` and constants), the counts also have a mean over seeds.
// Counts are 128-bit (Count, PredictedCounts: api/anygeo.hpp), exact to about 3.4e38 faces; past
// that a count is flagged as overflowing rather than wrapped.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/stage_runner.hpp"

namespace anygeo {

// `means`: whether to find PredictedCounts::expected, which runs guards (a millisecond or so).
std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched,
                                            bool means = true);
// The same from other start faces than the subdivision's own (a mesh's).
std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, const std::vector<Face>& start,
                                            int generations, Unmatched unmatched, bool means = true);

// For telling how far a run is: by generation g (0..last) and a face's state, at most how many
// faces of generation `last` a face of generation g in that state has below it. A face's state is
// count_state() of its size and target.
std::vector<std::vector<double>> subtree_bounds(const Subdivision& subdivision, int last, Unmatched unmatched);
std::size_t count_state(const Subdivision& subdivision, int size, std::uint32_t target);

}  // namespace anygeo
