// What applies a rule to a slice of faces: the bytecode VM, or (in the benchmark) a hand-written
// kernel, interchangeable under the same scheduler.
#pragma once

#include "program/bytecode.hpp"
#include "runtime/batch.hpp"

namespace anygeo {

class Expander {
 public:
  virtual ~Expander() = default;
  // Applies `rule` (of in.size() corners) to faces [begin, begin+count) of generation
  // `generation`, count <= kVectorLanes, and appends their children to `out`, which has room,
  // with the attribute planes `written` names beyond corners, rule and root.
  virtual void expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                      int generation, const FaceAttributes& written, Level& out) = 0;
};

}  // namespace anygeo
