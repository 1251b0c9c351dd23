// The bytecode interpreter: runs a rule's program one instruction at a time over a whole slice
// of lanes, so dispatch is paid once per slice and every instruction is a vectorisable loop.
#pragma once

#include <vector>

#include "program/bytecode.hpp"
#include "runtime/expander.hpp"

namespace anygeo {

class Vm final : public Expander {
 public:
  explicit Vm(const Subdivision& subdivision);
  void expand(const FaceBatch& in, std::size_t begin, std::size_t count, Level& out) override;

 private:
  const Subdivision& subdivision_;
  std::unique_ptr<float[]> scratch_;  // kVectorLanes floats per non-corner register, reused
  std::vector<float*> registers_;
};

}  // namespace anygeo
