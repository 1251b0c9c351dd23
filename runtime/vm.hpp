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
  void expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
              const FaceAttributes& written, Level& out) override;
  // Runs a guarded rule's guard over faces [begin, begin+count): taken[i] is 1 where it holds.
  void evaluate_guard(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                      int generation, std::uint8_t* taken);

 private:
  void bind(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, Level* out);
  void execute(const RuleProgram& rule, const std::vector<std::uint32_t>& code, const FaceBatch& in,
               std::size_t begin, std::size_t count, int generation, const FaceAttributes& written, Level* out);

  std::unique_ptr<float[]> scratch_;  // kVectorLanes floats per non-corner register, reused
  std::vector<float*> registers_;
  std::vector<std::uint8_t> flags_;  // MEASURE's non-finite flags, unread
};

}  // namespace anygeo
