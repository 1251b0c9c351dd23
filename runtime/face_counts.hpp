// Faces by size per generation, predicted without running: each rule's children by size make
// the counts a linear recurrence, count[g+1][s] = sum over t of count[g][t] * children(t -> s).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "compiler/bytecode.hpp"
#include "runtime/scheduler.hpp"

namespace anygeo {

struct PredictedCounts {
  std::array<std::uint64_t, kMaxFaceSize + 1> by_size{};
  std::uint64_t faces = 0;
  std::uint64_t corners = 0;
  bool overflow = false;  // the true count does not fit 64 bits; the numbers above are then meaningless
};

std::vector<PredictedCounts> predict_counts(const Subdivision& subdivision, int generations, Unmatched unmatched);

}  // namespace anygeo
