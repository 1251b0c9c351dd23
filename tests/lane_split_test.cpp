// A guard's two-way split of lanes against std::stable_partition, on the 32-bit planes split
// together and the 64-bit one, for counts around the 16-lane groups (a group partly filled, the taken run ending inside
// a group) and for groups all taken or all left.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "runtime/lane_split.hpp"

namespace anygeo {
namespace {

template <typename T>
std::vector<T> expected_split(const std::vector<T>& from, const std::vector<std::uint8_t>& holds) {
  std::vector<T> taken, left;
  for (std::size_t i = 0; i < from.size(); ++i) (holds[i] ? taken : left).push_back(from[i]);
  taken.insert(taken.end(), left.begin(), left.end());
  return taken;
}

// Guards on both sides: a split writes nothing before its lanes, nor further past them than it
// says it may.
template <typename T>
std::vector<T> guarded_plane(std::size_t count) {
  return std::vector<T>(count + LaneSplit::kGroup + LaneSplit::kSpill + LaneSplit::kGroup, T(7));
}

template <typename T>
void expect_guards_intact(const std::vector<T>& to, std::size_t count, std::size_t spill) {
  EXPECT_TRUE(std::all_of(to.begin(), to.begin() + LaneSplit::kGroup, [](T v) { return v == T(7); }));
  EXPECT_TRUE(std::all_of(to.begin() + LaneSplit::kGroup + count + spill, to.end(), [](T v) { return v == T(7); }));
}

// Three 32-bit planes split together (as a batch's corners are) and a 64-bit one on its own.
void expect_split_like_stable_partition(const LaneSplit& split, const std::vector<std::uint8_t>& holds) {
  const std::size_t count = holds.size();
  std::vector<std::vector<std::uint32_t>> from(3, std::vector<std::uint32_t>(count));
  std::vector<std::vector<std::uint32_t>> to(3, guarded_plane<std::uint32_t>(count));
  std::vector<LaneSplit::Plane> planes;
  for (std::size_t p = 0; p < from.size(); ++p) {
    std::iota(from[p].begin(), from[p].end(), static_cast<std::uint32_t>(1000 * (p + 1)));
    planes.push_back({to[p].data() + LaneSplit::kGroup, from[p].data()});
  }
  split.apply(planes.data(), planes.size());
  for (std::size_t p = 0; p < from.size(); ++p) {
    const std::vector<std::uint32_t> got(to[p].begin() + LaneSplit::kGroup, to[p].begin() + LaneSplit::kGroup + count);
    EXPECT_EQ(got, expected_split(from[p], holds)) << count << " lanes, plane " << p;
    expect_guards_intact(to[p], count, LaneSplit::kSpill);
  }
  std::vector<std::uint64_t> wide(count);
  std::iota(wide.begin(), wide.end(), std::uint64_t{1} << 40);
  std::vector<std::uint64_t> wide_to = guarded_plane<std::uint64_t>(count);
  split.apply(wide_to.data() + LaneSplit::kGroup, wide.data());
  const std::vector<std::uint64_t> got(wide_to.begin() + LaneSplit::kGroup,
                                       wide_to.begin() + LaneSplit::kGroup + count);
  EXPECT_EQ(got, expected_split(wide, holds)) << count << " lanes, 64-bit";
  expect_guards_intact(wide_to, count, 0);
}

TEST(LaneSplit, KeepsTheTakenLanesThenTheRestEachInOrderOnEveryPlane) {
  std::mt19937 random(5);
  for (std::size_t count : {1u, 5u, 15u, 16u, 17u, 31u, 32u, 33u, 100u, 1024u, 1031u})
    for (int odds : {0, 1, 2, 3, 4}) {  // of 4 that a lane is taken
      std::vector<std::uint8_t> holds(count);
      for (auto& h : holds) h = static_cast<std::uint8_t>(static_cast<int>(random() % 4) < odds);
      LaneSplit split;
      split.plan(holds.data(), count);
      EXPECT_EQ(split.count(), count);
      EXPECT_EQ(split.taken(), static_cast<std::size_t>(std::count(holds.begin(), holds.end(), 1)));
      expect_split_like_stable_partition(split, holds);
    }
}

TEST(LaneSplit, APlanIsReplacedByTheNextOneOfFewerLanes) {
  LaneSplit split;
  std::vector<std::uint8_t> many(40, 1);
  split.plan(many.data(), many.size());
  std::vector<std::uint8_t> few = {0, 1, 0};
  split.plan(few.data(), few.size());
  EXPECT_EQ(split.taken(), 1u);
  expect_split_like_stable_partition(split, few);
}

}  // namespace
}  // namespace anygeo
