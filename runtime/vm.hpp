// The bytecode interpreter: runs a rule's program one instruction at a time over a whole slice
// of lanes, so dispatch is paid once per slice and every instruction is a vectorisable loop.
#pragma once

#include <vector>

#include "program/bytecode.hpp"
#include "runtime/expander.hpp"

namespace anygeo {

// Values that stand in for `random(k)`'s draws, lane by lane, in place of the faces' paths: for
// asking how often a guard holds over chosen draws. values[i] holds stream streams[i]'s, one a
// lane of the batch the guard runs on.
struct Draws {
  std::vector<std::uint32_t> streams;
  std::vector<const float*> values;
  const float* of(std::uint32_t stream) const;
};

class Vm final : public Expander {
 public:
  explicit Vm(const Subdivision& subdivision);
  void expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
              const FaceAttributes& written, Level& out) override;
  // Runs a guarded rule's guard over faces [begin, begin+count): taken[i] is 1 where it holds.
  // With `draws`, `random(k)` reads them rather than the faces' paths.
  void evaluate_guard(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                      int generation, std::uint8_t* taken, const Draws* draws = nullptr);

 private:
  void bind(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, Level* out);
  void execute(const RuleProgram& rule, const std::vector<std::uint32_t>& code, const FaceBatch& in, std::size_t begin,
               std::size_t count, int generation, const FaceAttributes& written, Level* out,
               const Draws* draws = nullptr);

  std::unique_ptr<float[]> scratch_;  // kVectorLanes floats per non-corner register, reused
  std::vector<float*> registers_;
  std::vector<std::uint8_t> flags_;  // MEASURE's non-finite flags, unread
};

}  // namespace anygeo
