// Faces by size per generation, predicted without running: each rule's children by size make
// the counts a linear recurrence, count[g+1][s] = sum over t of count[g][t] * children(t -> s).
// Counts are 128-bit, exact to about 3.4e38 faces (Subdivision 43 passes 2^64 at generation 26);
// past that a count is flagged as overflowing rather than wrapped.
#pragma once

#include <array>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/stage_runner.hpp"

namespace anygeo {

__extension__ typedef unsigned __int128 Count;

struct PredictedCounts {
  std::array<Count, kMaxFaceSize + 1> by_size{};
  Count faces = 0;
  Count corners = 0;
  bool overflow = false;  // the true counts exceed 128 bits; the numbers above are meaningless
};

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched);
// The same from other start faces than the subdivision's own (a mesh's).
std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, const std::vector<Face>& start,
                                            int generations, Unmatched unmatched);

}  // namespace anygeo
