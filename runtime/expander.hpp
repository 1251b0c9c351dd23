// What applies a rule to a slice of faces: the bytecode VM, or (in the benchmark) a hand-written
// kernel, interchangeable under the same scheduler.
#pragma once

#include "runtime/batch.hpp"

namespace anygeo {

class Expander {
 public:
  virtual ~Expander() = default;
  // Applies the rule for in.size() to faces [begin, begin+count), count <= kVectorLanes, and
  // appends their children to `out`, which has room for them.
  virtual void expand(const FaceBatch& in, std::size_t begin, std::size_t count, Level& out) = 0;
};

}  // namespace anygeo
