// The runtime reproduces the seed's float32 arithmetic bit for bit: against the reference faces
// of generation 4, and against a scalar transcription of the seed's listing at generations 1 to 7.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "runtime/stats.hpp"
#include "runtime/vm.hpp"
#include "tests/seed_transcription.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

// int32 size, then size x (x, y, z) float32, little-endian, per face, in the seed's creation order.
std::vector<test::FaceRecord> read_reference(const std::string& path) {
  const std::string bytes = test::read_text(path);
  std::vector<test::FaceRecord> faces;
  std::size_t at = 0;
  auto word = [&] {
    std::uint32_t w;
    std::memcpy(&w, bytes.data() + at, 4);
    at += 4;
    return w;
  };
  while (at + 4 <= bytes.size()) {
    test::FaceRecord r{word()};
    for (std::uint32_t i = 0; i < r[0] * 3; ++i) r.push_back(word());
    faces.push_back(std::move(r));
  }
  EXPECT_EQ(at, bytes.size());
  return faces;
}

TEST(Exactness, GenerationFourEqualsTheReferenceFacesBitForBit) {
  const auto reference = read_reference(test::source_path("tests/data/sub43_g4.faces"));
  ASSERT_EQ(reference.size(), 1028u);
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  EXPECT_EQ(test::sorted(test::run_generation(sub, 4)), test::sorted(reference));
}

TEST(Exactness, GenerationsOneToSevenEqualTheScalarTranscriptionOfTheSeedBitForBit) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  seed::Subdivision43 seed;
  for (int g = 1; g <= 7; ++g) {
    seed.subdivide(g - 1);
    std::vector<test::FaceRecord> expected;
    for (const seed::Face& f : seed.faces()) {
      if (f.g != g) continue;
      test::FaceRecord r{static_cast<std::uint32_t>(f.nodes.size())};
      for (const seed::Node* n : f.nodes)
        for (float v : {n->x, n->y, n->z}) r.push_back(std::bit_cast<std::uint32_t>(v));
      expected.push_back(std::move(r));
    }
    SCOPED_TRACE("generation " + std::to_string(g));
    const auto actual = test::sorted(test::run_generation(sub, g));
    ASSERT_EQ(actual.size(), expected.size());
    EXPECT_TRUE(actual == test::sorted(expected));
  }
}

// The seed's getMinMaxValues over faces in its order: m = min(m, x) with Processing's min, from
// 100000 and -100000.
struct SeedMinMax {
  float min_area = 100000, min_perimeter = 100000, min_jaggedness = 100000;
  float max_area = -100000, max_perimeter = -100000, max_jaggedness = -100000;
  void add(const seed::Face& f) {
    auto min = [](float a, float b) { return (a < b) ? a : b; };
    auto max = [](float a, float b) { return (a > b) ? a : b; };
    const float area = seed::area(f), perimeter = seed::perimeter(f), jaggedness = seed::perimeter(f) / seed::area(f);
    min_area = min(min_area, area);
    max_area = max(max_area, area);
    min_perimeter = min(min_perimeter, perimeter);
    max_perimeter = max(max_perimeter, perimeter);
    min_jaggedness = min(min_jaggedness, jaggedness);
    max_jaggedness = max(max_jaggedness, jaggedness);
  }
  // Bit for bit; a NaN is any NaN (Java's floatToIntBits makes every NaN one).
  void expect_bits_of(const GenerationStats& g) const {
    auto same = [](float got, float expected) {
      return std::isnan(got) ? std::isnan(expected)
                             : std::bit_cast<std::uint32_t>(got) == std::bit_cast<std::uint32_t>(expected);
    };
    EXPECT_PRED2(same, g.min_area, min_area);
    EXPECT_PRED2(same, g.max_area, max_area);
    EXPECT_PRED2(same, g.min_perimeter, min_perimeter);
    EXPECT_PRED2(same, g.max_perimeter, max_perimeter);
    EXPECT_PRED2(same, g.min_jaggedness, min_jaggedness);
    EXPECT_PRED2(same, g.max_jaggedness, max_jaggedness);
  }
};

TEST(Exactness, StatsEqualTheSeedsGetMinMaxValuesAtGenerationsZeroToSix) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto gens = test::run_stats(sub, 6);
  seed::Subdivision43 seed;
  for (int g = 0; g <= 6; ++g) {
    if (g > 0) seed.subdivide(g - 1);
    SeedMinMax fold;
    for (const seed::Face& f : seed.faces())
      if (f.g == g) fold.add(f);
    SCOPED_TRACE("generation " + std::to_string(g));
    fold.expect_bits_of(gens[g]);
  }
}

// Most faces are folded sixteen at a time as they are measured, in any order; a NaN (a face that
// is a point: 0 / 0) makes the order matter, and an overflowing edge an infinite perimeter. Either
// one, in the first or last of a slice's groups of sixteen or in its few last faces, still gives
// the seed's sequential fold.
TEST(Exactness, StatsFoldNaNsAndInfinitiesInTheSeedsOrderWhereverInASliceTheyFall) {
  const Subdivision sub = test::compile_text("rule T <A B C> { face A B C }\n");
  constexpr int kFaces = 40;  // two groups of sixteen, then eight
  for (const int odd_one : {-1, 0, 15, 16, 31, 32, 39})
    for (const bool point : {true, false}) {
      std::vector<std::unique_ptr<seed::Node>> nodes;
      auto node = [&](float x, float y, float z) { return nodes.emplace_back(new seed::Node{x, y, z, 0}).get(); };
      FaceBatch batch(3);
      SeedMinMax fold;
      for (int i = 0; i < kFaces; ++i) {
        // Faces 1 and 2, the largest and the smallest, hold all six extremes, which an odd one
        // after them takes out of the seed's fold (it starts again after a NaN).
        const float s = i == 1 ? 9.0f : i == 2 ? 0.01f : 0.1f + 0.037f * static_cast<float>(i * 7 % kFaces);
        seed::Face f{{node(s, 0.3f * s, 0.01f * s), node(1.7f * s, s, 0.2f * s), node(0.4f * s, 2.9f * s, s)}, 0};
        if (i == odd_one)
          f.nodes = point ? std::vector<const seed::Node*>(3, node(s, s, s))
                          : std::vector<const seed::Node*>{node(0, 0, 0), node(3e38f, 0, 0), node(0, 3e38f, 0)};
        LooseFace face;
        for (const seed::Node* n : f.nodes) face.corners.push_back({n->x, n->y, n->z});
        batch.append(face);
        fold.add(f);
      }
      StatsSink stats(sub, 0);
      stats.consume(0, batch, 0, kFaces);
      stats.level_done(0);
      SCOPED_TRACE(fmt::format("{} at face {}", point ? "a point" : "an overflowing edge", odd_one));
      const std::vector<GenerationStats> result = stats.results({});
      fold.expect_bits_of(result[0]);
      EXPECT_EQ(result[0].non_finite, 0u);
      // The odd ones are what they are meant to be: a NaN last leaves the fold NaN.
      if (point && odd_one == kFaces - 1) {
        EXPECT_TRUE(std::isnan(result[0].min_jaggedness));
      }
      if (!point && odd_one >= 0) {
        EXPECT_EQ(result[0].max_perimeter, std::numeric_limits<float>::infinity());
      }
    }
}

TEST(Exactness, TheTranscriptionItselfMatchesTheReferenceAndTheSeedsNodeCount) {
  seed::Subdivision43 seed;
  for (int g = 0; g < 4; ++g) seed.subdivide(g);
  std::vector<test::FaceRecord> g4;
  for (const seed::Face& f : seed.faces()) {
    if (f.g != 4) continue;
    test::FaceRecord r{static_cast<std::uint32_t>(f.nodes.size())};
    for (const seed::Node* n : f.nodes)
      for (float v : {n->x, n->y, n->z}) r.push_back(std::bit_cast<std::uint32_t>(v));
    g4.push_back(std::move(r));
  }
  // The reference is in the seed's creation order, which the transcription keeps.
  EXPECT_EQ(g4, read_reference(test::source_path("tests/data/sub43_g4.faces")));
  EXPECT_EQ(seed.node_count(), 2381u);
}

}  // namespace
}  // namespace anygeo
