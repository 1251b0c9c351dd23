// The scheduler and VM on small rules: unmatched faces, per-face weights, slices of every length.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "cli/report.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

float value(std::uint32_t bits) { return std::bit_cast<float>(bits); }

// A triangle rule whose children are a triangle and a quad, and no quad rule.
const char* kTriangleOnly =
    "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
    "rule T <A B C> { node m = mid(A, B)  face A m C  face m B C A }\n";

TEST(Runtime, FacesOfASizeWithoutARuleAreCarriedUnchangedByDefault) {
  const Subdivision s = test::compile_text(kTriangleOnly);
  const auto g1 = test::run_generation(s, 1);
  const auto g3 = test::run_generation(s, 3);
  // g1: 1 triangle + 1 quad; each later generation splits the triangle again and keeps the quads.
  ASSERT_EQ(g1.size(), 2u);
  ASSERT_EQ(g3.size(), 4u);
  std::size_t quads = 0;
  for (const auto& f : g3) quads += f[0] == 4;
  EXPECT_EQ(quads, 3u);
  // The first quad of generation 1 is still there, bit for bit, in generation 3.
  for (const auto& f : g1)
    if (f[0] == 4) {
      EXPECT_NE(std::find(g3.begin(), g3.end(), f), g3.end());
    }
}

TEST(Runtime, FacesOfASizeWithoutARuleAreDroppedWhenAsked) {
  const Subdivision s = test::compile_text(kTriangleOnly);
  const auto g3 = test::run_generation(s, 3, Unmatched::drop);
  ASSERT_EQ(g3.size(), 2u);  // g1 keeps its quad, g2 drops it; each triangle makes one of each
}

TEST(Runtime, APerFaceWeightIsComputedForEachFaceSeparately) {
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0)  face (0, 0, 0) (2, 0, 0) (0, 1, 0) }\n"
      "rule T <A B C> { let w = B.x / 4  node p = edge(A, B, w)  face p B C }\n");
  const auto g1 = test::sorted(test::run_generation(s, 1));
  ASSERT_EQ(g1.size(), 2u);
  // p.x = w*A.x + (1-w)*B.x with A.x = 0: (1 - 0.25) * 1 and (1 - 0.5) * 2.
  EXPECT_EQ(value(g1[0][1]), 0.75f);
  EXPECT_EQ(value(g1[1][1]), 1.0f);
}

TEST(Runtime, FacesExpandedTogetherOrEachFromItsOwnStartGiveTheSameFaces) {
  // 3^7 = 2187 triangles: several full vectors and a ragged tail, against runs of 729 faces.
  const char* rules =
      "start { face (0.1, 0.2, 0) (1, 0, 0) (0, 1, 0.5) }\n"
      "rule T <A B C> { let s = length_xy(A) / 10  node c = centroid(A, B, C) + s\n"
      "  face A B c  face B C c  face C A c }\n";
  const Subdivision s = test::compile_text(rules);
  const auto all = test::sorted(test::run_generation(s, 7));
  ASSERT_EQ(all.size(), 2187u);
  // The same generation reached from each face of generation 1 separately.
  std::vector<test::FaceRecord> pieces;
  for (const auto& f : test::run_generation(s, 1)) {
    Subdivision one = test::compile_text(rules);
    one.start = {Face{}};
    for (int c = 0; c < 3; ++c) one.start[0].push_back({value(f[1 + 3 * c]), value(f[2 + 3 * c]), value(f[3 + 3 * c])});
    for (auto& r : test::run_generation(one, 6)) pieces.push_back(std::move(r));
  }
  EXPECT_TRUE(test::sorted(pieces) == all);
}

TEST(Runtime, StatsFollowTheSeedsAreaFormulaForTheUnitQuad) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto g = test::run_stats(s, 1);
  EXPECT_EQ(g[0].min_area, 1.0f);
  EXPECT_EQ(g[0].max_perimeter, 4.0f);
  EXPECT_EQ(g[0].min_jaggedness, 4.0f);
  EXPECT_GT(g[1].max_area, g[1].min_area);
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

TEST(Runtime, EveryFaceKnowsTheRuleThatMadeItAndTheStartFaceItDescendsFrom) {
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (1, 0, 0) (1, 1, 0) (0, 1, 0)  face (2, 0, 0) (3, 0, 0) (2, 1, 0) }\n"
      "rule T <A B C> { node m = mid(A, B)  face A m C  face m B C A }\n"
      "rule Q <A B C D> { node m = mid(A, C)  face A B m  face B C m  face C D m  face D A m }\n");
  test::CollectSink sink;
  test::run_vm(s, RunOptions{3, Unmatched::keep, 2}, sink);
  std::size_t from_quad_root = 0, from_triangle_root = 0;
  for (const auto& f : sink.faces) {
    if (f.generation == 0) {
      EXPECT_EQ(f.rule, kStartShape);
      continue;
    }
    // Triangles come from both rules, quads only from T (rule 0).
    if (f.record[0] == 4) {
      EXPECT_EQ(f.rule, 0u);
    }
    EXPECT_LT(f.rule, 2u);
    (f.root == 0 ? from_quad_root : from_triangle_root) += f.generation == 3;
    EXPECT_LT(f.root, 2u);
  }
  // The quad's subtree: 4 triangles, then 4 x (1 + 1), then ...; both roots have descendants.
  EXPECT_GT(from_quad_root, 0u);
  EXPECT_GT(from_triangle_root, 0u);
  EXPECT_EQ(from_quad_root + from_triangle_root, test::run_generation(s, 3).size());
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

TEST(Runtime, FacesWithNonFiniteCoordinatesAreKeptAndCountedByTheRuleThatMadeThem) {
  // A degenerate start face (two equal corners) makes the rule divide by zero.
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (0, 0, 0) (1, 1, 0) }\n"
      "rule T <A B C> { let s = 1 / (B.x - A.x)  node m = mid(A, C) + s  face A m C }\n");
  const auto stats = test::run_stats(s, 2);
  EXPECT_EQ(stats[1].faces, 1u);
  EXPECT_EQ(stats[1].non_finite, 1u);
  EXPECT_EQ(stats[1].non_finite_by_rule[0], 1u);
  // Generation 2 is finite again: its face drops the infinite corner (A m C with a new m).
  EXPECT_EQ(stats[2].non_finite, 0u);
  EXPECT_EQ(cli::non_finite_warnings(stats, make_program(s).rule_names()),
            "warning: generation 1: 1 face with NaN or infinite coordinates, made by rule T (1)\n");
}

TEST(Runtime, ARunWithoutMeasuresCountsTheNonFiniteFacesAMeasuringRunCounts) {
  // In one slice: a degenerate face (its children get an infinite corner, and theirs some), an
  // ordinary one, and one with corners near the largest float (finite, though its measures are
  // not). A run that measures nothing finds them from the coordinates alone, face by face only
  // in a slice that has one.
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (0, 0, 0) (1, 1, 0)  face (0, 0, 0) (1, 0, 0) (0, 1, 0)"
      "  face (0, 0, 0) (3e38, 0, 0) (0, 3e38, 0) }\n"
      "rule T <A B C> { let s = 1 / (B.x - A.x)  node m = mid(A, C) + s  face A m C  face m B C }\n");
  const auto measured = test::run_stats(s, 3);
  const auto bare = test::run_stats(s, 3, false);
  EXPECT_EQ(measured[1].non_finite, 2u);
  for (int g = 0; g <= 3; ++g) {
    EXPECT_EQ(bare[g].faces, measured[g].faces) << "generation " << g;
    EXPECT_EQ(bare[g].non_finite, measured[g].non_finite) << "generation " << g;
    EXPECT_EQ(bare[g].non_finite_by_rule, measured[g].non_finite_by_rule) << "generation " << g;
  }
  EXPECT_LT(bare[3].non_finite, bare[3].faces);
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

TEST(Runtime, StatsOfAFaceOfNineCornersFanItFromItsFirstCorner) {
  // The unit square with five more corners on its edges: every triangle of the fan, and every
  // edge, is exact in float32, so area 1 and perimeter 4 are what the fan must give.
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (0.25, 0, 0) (0.5, 0, 0) (1, 0, 0) (1, 0.5, 0) (1, 1, 0) (0.5, 1, 0) (0, 1, 0)"
      " (0, 0.5, 0) }\n"
      "rule T <A B C> { face A B C }\n");
  const auto g = test::run_stats(s, 0);
  EXPECT_EQ(g[0].faces_by_size[9], 1u);
  EXPECT_EQ(g[0].min_area, 1.0f);
  EXPECT_EQ(g[0].max_perimeter, 4.0f);
  EXPECT_EQ(g[0].max_jaggedness, 4.0f);
}

TEST(Runtime, FacesWhoseMeasuresOverflowAreFiniteAndTheirInfinitePerimeterIsFolded) {
  // Finite corners whose edges' squares overflow: the perimeter is infinite (the measures find
  // non-finite faces from it), yet no coordinate is, so the face is not counted as non-finite.
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (3e38, 0, 0) (0, 3e38, 0)  face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
      "rule T <A B C> { face A B C }\n");
  const auto g = test::run_stats(s, 0);
  EXPECT_EQ(g[0].non_finite, 0u);
  EXPECT_EQ(g[0].max_perimeter, std::numeric_limits<float>::infinity());
  EXPECT_EQ(g[0].min_area, 0.5f);
}

// The seed's sequential fold, m = min(m, x) with Processing's min, from its start value.
float sequential_min(const std::vector<float>& v) {
  float m = 100000;
  for (float x : v) m = seed_min(m, x);
  return m;
}

TEST(Runtime, SeedFoldsOfConsecutivePartsGiveTheSequentialFoldWhereverTheNaNsFall) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> v(3000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0f + static_cast<float>((i * 7919) % 1000);
  for (std::size_t at : {std::size_t{5}, std::size_t{1023}, std::size_t{1024}, std::size_t{2999}}) {
    std::vector<float> w = v;
    w[at] = nan;
    for (std::size_t cut : {std::size_t{1}, std::size_t{16}, std::size_t{1024}, std::size_t{1500}}) {
      SeedFold<false> min, part_min;
      SeedFold<true> max, part_max;
      add(min, max, w.data(), cut);
      add(part_min, part_max, w.data() + cut, w.size() - cut);
      min.append(part_min);
      const float expected = sequential_min(w), got = min.result(100000);
      EXPECT_TRUE(std::bit_cast<std::uint32_t>(got) == std::bit_cast<std::uint32_t>(expected))
          << "NaN at " << at << ", cut at " << cut << ": " << got << " against " << expected;
    }
  }
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

// The centroids of seven and of nine nodes (the second the VM's general loop, past its fixed
// counts) and a shift by distance_xy: each coordinate is the seed's arithmetic in float32, the sum
// left to right, bit for bit. The corners are not exact in binary, so another order would show.
TEST(Runtime, CentroidsOfSevenAndOfNineNodesAndDistanceXYAreTheSeedsFloat32ArithmeticBitForBit) {
  const float corners[9][3] = {{0.1f, 0.2f, 0.3f},  {1.7f, 0.3f, 0.05f}, {2.9f, 1.1f, 0.7f},
                               {3.3f, 2.6f, 0.11f}, {2.2f, 3.9f, 0.9f},  {1.3f, 3.7f, 0.13f},
                               {0.4f, 3.1f, 0.6f},  {-0.7f, 2.3f, 0.2f}, {-0.3f, 1.1f, 0.01f}};
  std::string start = "start { face";
  for (const auto& c : corners) start += fmt::format(" ({}, {}, {})", c[0], c[1], c[2]);
  const Subdivision s = test::compile_text(start + " }\n" + R"(
rule Nine <A B C D E F G H I> {
  node c7 = centroid(A, B, C, D, E, F, G) + distance_xy(A, E)
  node c9 = centroid(A, B, C, D, E, F, G, H, I)
  face c7 c9 A
}
)");
  const auto g1 = test::run_generation(s, 1);
  ASSERT_EQ(g1.size(), 1u);
  ASSERT_EQ(g1[0].size(), 1u + 9u);
  const float dx = corners[4][0] - corners[0][0], dy = corners[4][1] - corners[0][1];
  const float shift = std::sqrt(dx * dx + dy * dy);
  for (int axis = 0; axis < 3; ++axis) {
    float sum = corners[0][axis];
    for (int j = 1; j < 7; ++j) sum += corners[j][axis];
    const float c7 = axis == 2 ? sum / 7.0f + shift : sum / 7.0f;
    for (int j = 7; j < 9; ++j) sum += corners[j][axis];
    const float c9 = sum / 9.0f;
    EXPECT_EQ(g1[0][1 + axis], std::bit_cast<std::uint32_t>(c7)) << axis;
    EXPECT_EQ(g1[0][4 + axis], std::bit_cast<std::uint32_t>(c9)) << axis;
    EXPECT_EQ(g1[0][7 + axis], std::bit_cast<std::uint32_t>(corners[0][axis])) << axis;
  }
}

// A parent's corners reach its children through the VM's passes: stored by the first instruction
// that reads them axis by axis (an edge with a weight per face, a constant edge, a centroid), or
// copied where no pass has room (A, a corner of three children). 37 faces: two vectors' worth of
// tails. Every child is checked against the seed's float32 arithmetic, bit for bit.
TEST(Runtime, EveryChildHoldsItsParentsCornersAndNodesBitForBitWhicheverPassStoresThem) {
  using P = std::array<float, 3>;
  std::vector<std::array<P, 4>> quads;
  std::string start = "start {";
  for (int k = 0; k < 37; ++k) {
    const float t = 0.37f * static_cast<float>(k);
    quads.push_back({P{0.1f + t, 0.2f, 0.3f * t}, P{1.7f + t, 0.3f - t, 0.05f}, P{2.9f, 1.1f + t, 0.7f - t},
                     P{-0.3f * t, 2.6f, 0.11f}});
    start += " face";
    for (const P& c : quads.back()) start += fmt::format(" ({}, {}, {})", c[0], c[1], c[2]);
  }
  const Subdivision s = test::compile_text(start + " }\n" + R"(
rule Q <A B C D> {
  let w = A.x / 8 + 0.25
  node p = edge(A, B, w)
  node q = edge(C, D, 0.3)
  node c = centroid(A, B, C, D)
  face A p c
  face p B c q
  face q D A c
  face A c q B C
}
)");
  std::vector<test::FaceRecord> expected;
  const auto record = [&expected](std::initializer_list<P> corners) {
    test::FaceRecord r{static_cast<std::uint32_t>(corners.size())};
    for (const P& c : corners)
      for (float v : c) r.push_back(std::bit_cast<std::uint32_t>(v));
    expected.push_back(r);
  };
  for (const auto& [A, B, C, D] : quads) {
    const float w = A[0] / 8 + 0.25f, v = 1 - w, k = 0.3f, l = 1 - k;
    P p, q, c;
    for (int axis = 0; axis < 3; ++axis) {
      p[axis] = w * A[axis] + v * B[axis];
      q[axis] = k * C[axis] + l * D[axis];
      c[axis] = (A[axis] + B[axis] + C[axis] + D[axis]) / 4;
    }
    record({A, p, c});
    record({p, B, c, q});
    record({q, D, A, c});
    record({A, c, q, B, C});
  }
  EXPECT_EQ(test::sorted(test::run_generation(s, 1)), test::sorted(expected));
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

// Bits, so that NaN extremes compare too.
std::vector<std::uint32_t> extremes(const std::vector<GenerationStats>& stats) {
  std::vector<std::uint32_t> bits;
  for (const GenerationStats& g : stats)
    for (float v : {g.min_area, g.max_area, g.min_perimeter, g.max_perimeter, g.min_jaggedness, g.max_jaggedness})
      bits.push_back(std::bit_cast<std::uint32_t>(v));
  return bits;
}

TEST(Runtime, StatisticsTakenAsTheLastGenerationIsMadeAreTheWholeLevelsWhereverTheNaNsFall) {
  // One unit: P makes a small triangle and a large quad; then both T and Q make a triangle and a
  // quad. The statistics get T's children, then Q's, as they are made; the level's batches hold
  // the triangles (T's, Q's) and then the quads (T's, Q's). The seed's fold restarts after a NaN:
  // Q's triangle is NaN (zero over zero), so the smallest area is the smaller of the quads, T's,
  // which a fold in the order made would have passed already.
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (1, 0, 0) (10, 0, 0) (10, 10, 0) (0, 10, 0) }\n"
      "rule P <A B C D E> { face A B E  face B C D E }\n"
      "rule T <A B C> { node m = mid(A, B)  face A m C  face m B C A }\n"
      "rule Q <A B C D> { let s = 0 / (A.y - B.y)  node m = mid(A, B) + s  node n = mid(A, B)\n"
      "  face A m D  face n B C D }\n");
  RunSettings settings;
  settings.generations = 2;
  const RunReport as_made = run(make_program(s), settings);
  test::CollectSink collect;  // a sink that takes levels whole: the statistics do too, beside it
  const RunReport whole = run(make_program(s), settings, &collect);
  const GenerationStats& last = as_made.generations[2];
  EXPECT_EQ(last.non_finite, 1u);
  EXPECT_EQ(last.non_finite_by_rule[2], 1u);  // Q's, though its batch was made without a rule plane
  EXPECT_EQ(last.min_area, 5.0f);             // T's quad; Q's is 72.5
  EXPECT_EQ(extremes(as_made.generations), extremes(whole.generations));
  EXPECT_EQ(last.non_finite_by_rule, whole.generations[2].non_finite_by_rule);
}

TEST(Runtime, FacesAGuardLeavesToTheRulesAfterItKeepWhatThoseReadWhereTheLastGenerationIsMadeForTheStatistics) {
  // Quads open by chance (Opening), or else go to Cell, whose lift reads `random` and `index`;
  // Opening's triangles go to Tri by chance, or else are carried. In the last generation, which
  // the statistics take as it is made, a guard's split moves the corners and what the rules after
  // it read, and, where faces may be carried, everything; taken whole, beside a sink that takes
  // levels whole, the same generation is made from splits that move every plane.
  const Subdivision s = test::compile_text(
      "start { face (0, 0, 0) (8, 0, 0) (8, 8, 0) (0, 8, 0) }\n"
      "rule Opening <A B C D> when random < 0.3 {\n"
      "  node m = centroid(A, B, C, D)  face A B m  face B C m  face C D m  face D A m }\n"
      "rule Cell <A B C D> { let s = random(1) * distance(A, C) / 4 + index / 8\n"
      "  node ab = mid(A, B)  node bc = mid(B, C)  node cd = mid(C, D)  node da = mid(D, A)\n"
      "  node m = centroid(A, B, C, D) + s\n"
      "  face A ab m da  face ab B bc m  face m bc C cd  face da m cd D }\n"
      "rule Tri <A B C> when random < 0.5 { node m = mid(A, B) + 0.25  face A m C  face m B C }\n");
  for (int generations : {3, 5}) {
    RunSettings settings;
    settings.generations = generations;
    settings.seed = 3;
    const RunReport as_made = run(make_program(s), settings);
    test::CollectSink collect;
    const RunReport whole = run(make_program(s), settings, &collect);
    const GenerationStats& last = as_made.generations[generations];
    EXPECT_GT(last.faces_by_size[3], 0u) << generations;
    EXPECT_GT(last.faces_by_size[4], 0u) << generations;
    EXPECT_EQ(last.faces_by_size, whole.generations[generations].faces_by_size) << generations;
    EXPECT_EQ(extremes(as_made.generations), extremes(whole.generations)) << generations;
  }
}

TEST(Runtime, ABatchRecordsTheRuleAndGenerationItsFacesShareAndWritesThemIntoThePlanesWhenOtherFacesJoin) {
  using Lanes = std::vector<std::uint32_t>;
  FaceBatch batch(3);
  batch.keep_generations(true);
  batch.reserve(8);
  const std::array<std::uint32_t, 2> roots{7, 9};
  batch.rule()[0] = batch.rule()[1] = 99;  // stale lanes, which a recorded value must not show
  batch.generation_made()[0] = 99;
  // Made without origins: the rule is recorded, as is the generation.
  batch.grow_children(1, 2, 4, nullptr, 3);
  batch.grow_children(1, 2, 4, nullptr, 3);
  EXPECT_EQ(batch.count(), 4u);
  for (std::size_t lane = 0; lane < 4; ++lane) {
    EXPECT_EQ(batch.rule_of(lane), 4u);
    EXPECT_EQ(batch.generation_made_in(lane, 3), 3u);
  }
  // Another rule's children, with roots: the recorded rule goes into the plane first, then theirs;
  // the generation, the same, stays recorded.
  batch.grow_children(2, 2, 5, roots.data(), 3);
  const Lanes rules{4, 4, 4, 4, 5, 5, 5, 5};
  EXPECT_EQ(Lanes(batch.rule(), batch.rule() + 8), rules);
  for (std::size_t lane = 0; lane < 8; ++lane) EXPECT_EQ(batch.rule_of(lane), rules[lane]) << lane;
  EXPECT_EQ(Lanes(batch.root() + 4, batch.root() + 8), (Lanes{7, 9, 7, 9}));
  // Copied into an empty batch, the faces keep their recorded values; a face of an older
  // generation joining them (a carried one) spells the generation out.
  FaceBatch copy(3);
  copy.keep_generations(true);
  copy.append(batch, 2, 4);
  EXPECT_EQ(copy.generation_of(3), 3u);
  copy.append(LooseFace{.corners = Face(3), .rule = 6, .generation_made = 1});
  EXPECT_EQ(Lanes(copy.generation_made(), copy.generation_made() + 5), (Lanes{3, 3, 3, 3, 1}));
  EXPECT_EQ(Lanes(copy.rule(), copy.rule() + 5), (Lanes{4, 4, 5, 5, 6}));
  // Children of a later generation after it go into the plane too.
  copy.grow_children(1, 1, 2, nullptr, 4);
  EXPECT_EQ(copy.generation_of(5), 4u);
  EXPECT_EQ(copy.generation_made()[5], 4u);
  // Cleared, a batch records again; a face appended spells the recorded rule out the same way.
  batch.clear();
  batch.grow_children(3, 1, 2, nullptr, 1);
  batch.append(LooseFace{.corners = Face(3), .rule = 6, .generation_made = 1});
  EXPECT_EQ(Lanes(batch.rule(), batch.rule() + 4), (Lanes{2, 2, 2, 6}));
  EXPECT_EQ(Lanes(batch.generation_made(), batch.generation_made() + 4), (Lanes{1, 1, 1, 1}));
}

}  // namespace
}  // namespace anygeo
