// Subdivision 43's faces by size and the seed's allNodes at every generation, against the table
// of the seed's listing (*Facade, Any Geometry*, "Class of Subdivision 43"); and the nodes each rule
// creates per application.
#include <gtest/gtest.h>

#include "runtime/face_counts.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

struct Row {
  int g;
  std::uint64_t faces, triangles, quads, pentagons, octagons, corners, all_nodes;
};
constexpr Row kSeedTable[] = {
    {0, 1, 0, 1, 0, 0, 4, 4},
    {1, 5, 4, 0, 0, 1, 20, 16},
    {2, 32, 12, 16, 4, 0, 120, 77},
    {3, 172, 120, 36, 0, 16, 632, 413},
    {4, 1028, 504, 424, 64, 36, 3816, 2381},
    {5, 5752, 3528, 1656, 144, 424, 21320, 13649},
    {6, 33560, 17928, 12280, 1696, 1656, 124632, 78569},
    {7, 190696, 111384, 60408, 6624, 12280, 707144, 450161},
    {8, 1101704, 608904, 383272, 49120, 60408, 4088664, 2586521},
    {9, 6298648, 3605400, 2068344, 241632, 383272, 23363912, 14838113},
};

TEST(Subdivision43, ProducesTheSeedsFacesBySizeAndNodeCountsAtGenerationsZeroToNine) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto gens = test::run_stats(sub, 9, false);
  ASSERT_EQ(gens.size(), 10u);
  for (const Row& row : kSeedTable) {
    SCOPED_TRACE("generation " + std::to_string(row.g));
    const GenerationStats& s = gens[row.g];
    EXPECT_EQ(s.faces, row.faces);
    EXPECT_EQ(s.faces_by_size[3], row.triangles);
    EXPECT_EQ(s.faces_by_size[4], row.quads);
    EXPECT_EQ(s.faces_by_size[5], row.pentagons);
    EXPECT_EQ(s.faces_by_size[8], row.octagons);
    EXPECT_EQ(s.corners, row.corners);
    EXPECT_EQ(s.all_nodes, row.all_nodes);
  }
}

TEST(Subdivision43, PredictedCountsEqualTheSeedTableWithoutRunning) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto predicted = predict_counts(sub, 12, Unmatched::keep);
  for (const Row& row : kSeedTable) {
    EXPECT_EQ(predicted[row.g].faces, row.faces);
    EXPECT_EQ(predicted[row.g].corners, row.corners);
    EXPECT_EQ(predicted[row.g].by_size[8], row.octagons);
  }
  EXPECT_EQ(predicted[12].faces, 1193728904u);
  EXPECT_EQ(predicted[12].corners, 4429078488u);
}

TEST(Subdivision43, EachRuleCreatesTheSeedsNumberOfNodesPerApplication) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  EXPECT_EQ(sub.rule(4)->nodes_per_application, 12);
  EXPECT_EQ(sub.rule(3)->nodes_per_application, 10);
  EXPECT_EQ(sub.rule(5)->nodes_per_application, 6);
  EXPECT_EQ(sub.rule(8)->nodes_per_application, 21);
  EXPECT_EQ(sub.rule(4)->name, "Q12");
  EXPECT_EQ(sub.rule(8)->children_by_size[5], 4);
  EXPECT_EQ(sub.rule(8)->children_by_size[4], 4);
}

}  // namespace
}  // namespace anygeo
