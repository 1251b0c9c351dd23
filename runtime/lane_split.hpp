// A guard's two-way split of a range of lanes: those where it holds, then the rest, each in their
// order (a stable partition, or stream compaction into two runs). Planned once from the guard's
// results and then applied to every plane of the faces, so the work that depends on the results
// (which lanes go where, how many) is not repeated for each of a face's 15 to 30 planes.
//
// The plan is a permutation per group of 16 lanes, those taken first: applied in a register to a
// group of any plane, it leaves the taken lanes at the front, to be stored at the taken run's
// end, and the rest behind them, to be stored (under a mask) at the rest's end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace anygeo {

class LaneSplit {
 public:
  static constexpr std::size_t kGroup = 16;  // 32-bit lanes in an AVX-512 register

  // From holds[0..count): 1 where the lane is taken, 0 where it is left.
  void plan(const std::uint8_t* holds, std::size_t count);
  std::size_t count() const { return count_; }
  std::size_t taken() const { return taken_; }

  // to[0..taken) and to[taken..count): the taken and the left lanes of from[0..count).
  void apply(std::uint32_t* __restrict to, const std::uint32_t* __restrict from) const;
  void apply(float* __restrict to, const float* __restrict from) const;
  void apply(std::uint64_t* __restrict to, const std::uint64_t* __restrict from) const;

 private:
  std::size_t count_ = 0, taken_ = 0;
  std::vector<std::uint32_t> order_;       // per group, its lane numbers (0..15), the taken first
  std::vector<std::uint16_t> taken_mask_;  // per group, bit i set where lane i is taken
};

}  // namespace anygeo
