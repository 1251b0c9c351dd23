// A guard's two-way split of lanes against std::stable_partition, on every plane type a batch
// has, for counts around the 16-lane groups (a group partly filled, the taken run ending inside a
// group) and for groups all taken or all left.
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

template <typename T>
void expect_split_like_stable_partition(const LaneSplit& split, const std::vector<std::uint8_t>& holds) {
  std::vector<T> from(holds.size());
  std::iota(from.begin(), from.end(), T(1000));
  // Guards on both sides: the split writes nothing outside its lanes.
  std::vector<T> to(holds.size() + 2 * LaneSplit::kGroup, T(7));
  split.apply(to.data() + LaneSplit::kGroup, from.data());
  const std::vector<T> got(to.begin() + LaneSplit::kGroup, to.begin() + LaneSplit::kGroup + holds.size());
  EXPECT_EQ(got, expected_split(from, holds)) << holds.size() << " lanes";
  EXPECT_TRUE(std::all_of(to.begin(), to.begin() + LaneSplit::kGroup, [](T v) { return v == T(7); }));
  EXPECT_TRUE(std::all_of(to.end() - LaneSplit::kGroup, to.end(), [](T v) { return v == T(7); }));
}

TEST(LaneSplit, KeepsTheTakenLanesThenTheRestEachInOrderOnEveryPlaneType) {
  std::mt19937 random(5);
  for (std::size_t count : {1u, 5u, 15u, 16u, 17u, 31u, 32u, 33u, 100u, 1024u, 1031u})
    for (int odds : {0, 1, 2, 3, 4}) {  // of 4 that a lane is taken
      std::vector<std::uint8_t> holds(count);
      for (auto& h : holds) h = static_cast<std::uint8_t>(static_cast<int>(random() % 4) < odds);
      LaneSplit split;
      split.plan(holds.data(), count);
      EXPECT_EQ(split.count(), count);
      EXPECT_EQ(split.taken(), static_cast<std::size_t>(std::count(holds.begin(), holds.end(), 1)));
      expect_split_like_stable_partition<std::uint32_t>(split, holds);
      expect_split_like_stable_partition<float>(split, holds);
      expect_split_like_stable_partition<std::uint64_t>(split, holds);
    }
}

TEST(LaneSplit, APlanIsReplacedByTheNextOneOfFewerLanes) {
  LaneSplit split;
  std::vector<std::uint8_t> many(40, 1);
  split.plan(many.data(), many.size());
  std::vector<std::uint8_t> few = {0, 1, 0};
  split.plan(few.data(), few.size());
  EXPECT_EQ(split.taken(), 1u);
  expect_split_like_stable_partition<std::uint32_t>(split, few);
}

}  // namespace
}  // namespace anygeo
