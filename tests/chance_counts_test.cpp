// The mean counts of files whose faces choose by chance: each rule's share of the draws its
// guards hold for, carried through the counts' recurrence (PredictedCounts::expected).
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/face_counts.hpp"
#include "runtime/scheduler.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

// A quad becomes one, two or three triangles, by the first of the rules whose guard holds
// (`GUARD_A`, `GUARD_B`); triangles have no rule and are carried, so generation 1's mean number
// of triangles is 1 * share(A) + 2 * share(B) + 3 * share(neither).
Subdivision triangles_by(const std::string& guard_a, const std::string& guard_b) {
  return test::compile_text(
      "rule One <A B C D> when " + guard_a + " { face A B C }\n" + "rule Two <A B C D> when " + guard_b +
      " { face A B C  face A C D }\n" +
      "rule Three <A B C D> { node m = centroid(A, B, C, D)  face A B m  face B C m  face C D m }\n");
}

double mean_triangles(const Subdivision& s) {
  const PredictedCounts counts = predict_counts(s, 1, Unmatched::keep)[1];
  EXPECT_FALSE(counts.exact);
  if (!counts.expected) {
    ADD_FAILURE() << "no mean where the guards read only chance";
    return 0;
  }
  return counts.expected->by_size[3];
}

TEST(ChanceCounts, GuardsOnOneStreamShareItsDrawsAndGuardsOnTwoStreamsAreIndependent) {
  // The second rule is offered what the first left: draws in [0.3, 0.6).
  EXPECT_NEAR(mean_triangles(triangles_by("random < 0.3", "random < 0.6")), 0.3 * 1 + 0.3 * 2 + 0.4 * 3, 1e-3);
  // One stream drawn twice is one draw.
  EXPECT_NEAR(mean_triangles(triangles_by("random < 0.5 and random < 0.25", "random >= 2")), 0.25 * 1 + 0.75 * 3, 1e-3);
  // Two streams are two draws.
  EXPECT_NEAR(mean_triangles(triangles_by("random < 0.5 and random(1) < 0.5", "random(1) < 0.5")),
              0.25 * 1 + 0.25 * 2 + 0.5 * 3, 1e-3);
  // A guard on the generation as well as chance decides by the generation first.
  EXPECT_NEAR(mean_triangles(triangles_by("generation > 0 and random < 0.3", "random < 0.6")), 0.6 * 2 + 0.4 * 3, 1e-3);
}

// From generation 2 on, a share p of the cells opens into four frames kept for good (and a
// centre dropped), and the rest split into four cells: cells' mean c(g+1) = 4 c(g) (1 - p), and
// the frames' f(g+1) = f(g) + 4 c(g) p.
TEST(ChanceCounts, AWeatheredPanelsMeanFollowsTheShareOfCellsThatOpen) {
  const Subdivision weathered = test::compile_file("examples/choices/weathered.rules");
  const auto counts = predict_counts(weathered, 9, Unmatched::keep);
  const double p = 0.18;
  double cells = 16, frames = 0;
  for (int g = 2; g <= 9; ++g) {
    ASSERT_TRUE(counts[g].expected) << "generation " << g;
    const ExpectedCounts& mean = *counts[g].expected;
    EXPECT_NEAR(mean.faces / (cells + frames), 1.0, 1e-3) << "generation " << g;
    EXPECT_DOUBLE_EQ(mean.by_size[4], mean.faces);
    EXPECT_DOUBLE_EQ(mean.corners, 4 * mean.faces);
    EXPECT_LE(mean.faces, static_cast<double>(counts[g].faces));  // never above the bound
    frames += 4 * cells * p;
    cells *= 4 * (1 - p);
  }
}

// The mean is over seeds: forty seeds' runs of generation 6 average to it, within four standard
// errors of their mean (a fixed set of seeds, so the test gives the same answer every time).
TEST(ChanceCounts, RunsWithManySeedsAverageToTheMean) {
  const Subdivision weathered = test::compile_file("examples/choices/weathered.rules");
  const double expected = predict_counts(weathered, 6, Unmatched::keep)[6].expected.value().faces;
  constexpr int kSeeds = 40;
  double sum = 0, squares = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    RunOptions options;
    options.generations = 6;
    options.threads = 1;
    options.seed = static_cast<std::uint64_t>(seed);
    test::CollectSink sink(6);
    test::run_vm(weathered, options, sink);
    const auto faces = static_cast<double>(sink.faces.size());
    sum += faces;
    squares += faces * faces;
  }
  const double mean = sum / kSeeds;
  const double standard_error = std::sqrt((squares / kSeeds - mean * mean) / (kSeeds - 1));
  EXPECT_LT(std::abs(mean - expected), 4 * standard_error) << "mean " << mean << ", expected " << expected;
  EXPECT_GT(standard_error, 0);  // the seeds do choose differently
}

TEST(ChanceCounts, AGuardThatReadsTheFaceHasNoMeanAndOneOfTheGenerationAloneIsExact) {
  EXPECT_FALSE(predict_counts(triangles_by("area > 0.5", "random < 0.5"), 1, Unmatched::keep)[1].expected);
  EXPECT_FALSE(predict_counts(triangles_by("index == 0", "random < 0.5"), 1, Unmatched::keep)[1].expected);
  const PredictedCounts by_generation =
      predict_counts(triangles_by("generation == 0", "random < 0.5"), 1, Unmatched::keep)[1];
  EXPECT_TRUE(by_generation.exact);
  EXPECT_EQ(by_generation.by_size[3], 1u);
}

}  // namespace
}  // namespace anygeo
