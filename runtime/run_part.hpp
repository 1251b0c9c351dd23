// A run split across machines: part K of N does the K-th of N contiguous slices of the run's
// units of work (runtime/scheduler.hpp), or of a sweep's variants.
#pragma once

#include <cstdint>

namespace anygeo {

// Part `index` (1-based) of `count`: the whole run is part 1 of 1.
struct RunPart {
  int index = 1;
  int count = 1;
};

// Items [begin, end) of `total`: the part's contiguous slice, the same for every thread count.
struct PartSlice {
  std::uint64_t begin = 0, end = 0, total = 0;
};
// Throws std::invalid_argument unless 1 <= index <= count.
PartSlice slice_of(RunPart part, std::uint64_t total);

}  // namespace anygeo
