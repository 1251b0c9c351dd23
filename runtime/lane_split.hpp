// A guard's two-way split of a range of lanes: those where it holds, then the rest, each in their
// order (a stable partition, or stream compaction into two runs). Planned once from the guard's
// results and then applied to every plane of the faces, so the work that depends on the results
// (which lanes go where, how many) is not repeated for each of a face's 15 to 30 planes.
//
// The plan is two permutations per group of 16 lanes, one with the taken lanes first, one with the
// left lanes first, and where the group's lanes start in each run. It is applied group by group
// across all of a batch's planes, so a group's plan is loaded once, not once a plane, and each
// permuted register is stored whole: the lanes behind a group's own are overwritten by the next
// group's, or fall into the padding after the last. Only where the taken run ends is a store
// masked, not to spill into the rest. (Against a plane-by-plane split with masked stores, this
// took about half the time in a microbenchmark of 18 planes of 2,048 lanes.)
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace anygeo {

class LaneSplit {
 public:
  static constexpr std::size_t kGroup = 16;  // 32-bit lanes in an AVX-512 register
  // Lanes past the end of a plane's split that apply() may overwrite.
  static constexpr std::size_t kSpill = kGroup;

  // A plane of 32-bit lanes (a corner coordinate, an attribute): its lanes from[0..count) go to
  // to[0..taken) and to[taken..count).
  struct Plane {
    std::uint32_t* to;
    const std::uint32_t* from;
  };

  // From holds[0..count): 1 where the lane is taken, 0 where it is left.
  void plan(const std::uint8_t* holds, std::size_t count);
  std::size_t count() const { return count_; }
  std::size_t taken() const { return taken_; }

  // Splits each plane; each may be written up to kSpill lanes past to[count).
  void apply(const Plane* planes, std::size_t plane_count) const;
  // Splits a plane of 64-bit lanes, writing nothing past to[count).
  void apply(std::uint64_t* __restrict to, const std::uint64_t* __restrict from) const;

 private:
  template <std::size_t Groups, bool Whole>
  void split_groups(const Plane* planes, std::size_t plane_count, std::size_t g) const;

  std::size_t count_ = 0, taken_ = 0;
  std::vector<std::uint32_t> taken_first_;   // per group, its lane numbers (0..15), the taken first
  std::vector<std::uint32_t> left_first_;    // per group, its lane numbers, the left first
  std::vector<std::uint32_t> taken_before_;  // per group, the lanes taken in the groups before it
  std::vector<std::uint16_t> taken_mask_;    // per group, bit i set where lane i is taken
};

}  // namespace anygeo
