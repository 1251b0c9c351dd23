// The runtime reproduces the seed's float32 arithmetic bit for bit: against the reference faces
// of generation 4, and against a scalar transcription of the seed's listing at generations 1 to 7.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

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

TEST(Exactness, StatsEqualTheSeedsGetMinMaxValuesAtGenerationsZeroToSix) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  const auto gens = test::run_stats(sub, 6);
  seed::Subdivision43 seed;
  for (int g = 0; g <= 6; ++g) {
    if (g > 0) seed.subdivide(g - 1);
    float minArea = 100000, minPerimeter = 100000, minJaggedness = 100000;
    float maxArea = -100000, maxPerimeter = -100000, maxJaggedness = -100000;
    auto min = [](float a, float b) { return (a < b) ? a : b; };
    auto max = [](float a, float b) { return (a > b) ? a : b; };
    for (const seed::Face& f : seed.faces()) {
      if (f.g != g) continue;
      const float area = seed::area(f), perimeter = seed::perimeter(f), jaggedness = seed::perimeter(f) / seed::area(f);
      minArea = min(minArea, area);
      maxArea = max(maxArea, area);
      minPerimeter = min(minPerimeter, perimeter);
      maxPerimeter = max(maxPerimeter, perimeter);
      minJaggedness = min(minJaggedness, jaggedness);
      maxJaggedness = max(maxJaggedness, jaggedness);
    }
    SCOPED_TRACE("generation " + std::to_string(g));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(gens[g].min_area), std::bit_cast<std::uint32_t>(minArea));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(gens[g].max_area), std::bit_cast<std::uint32_t>(maxArea));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(gens[g].min_perimeter), std::bit_cast<std::uint32_t>(minPerimeter));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(gens[g].max_perimeter), std::bit_cast<std::uint32_t>(maxPerimeter));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(gens[g].min_jaggedness), std::bit_cast<std::uint32_t>(minJaggedness));
    EXPECT_EQ(std::bit_cast<std::uint32_t>(gens[g].max_jaggedness), std::bit_cast<std::uint32_t>(maxJaggedness));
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
