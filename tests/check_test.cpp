// anygeo-run --check: a file's `expect` blocks, and those of the rules it imports, verified like a
// test runner's, each failure a located error.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support.hpp"

namespace anygeo {
namespace {

class Check : public testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_.path(name)) << text;
    return dir_.path(name);
  }
  std::string check(const std::string& file, int& status) {
    std::string output;
    status = test::run_command(std::string(ANYGEO_RUN) + " " + file + " --check", output);
    return output;
  }
  test::TempDir dir_{"check"};
};

constexpr const char* kHalvingRule = "rule T <A B C> { node m = mid(B, C)  face m A B  face m C A }\n";

TEST_F(Check, AFileWhoseExpectationsHoldPassesAndSaysSo) {
  const std::string file =
      write("ok.rules", std::string("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n") + kHalvingRule +
                            "expect rule T { 2 triangles, 4 nodes, tiles }\n"
                            "expect generation 3 { 8 triangles, 31 nodes }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("  ok    rule T (" + file + "): 2 triangles, 4 nodes, tiles"), std::string::npos) << out;
  EXPECT_NE(out.find("  ok    generation 3: 8 triangles, 31 nodes"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ": 2 expectations, 2 passed, 0 failed"), std::string::npos) << out;
}

// Unlabelled triangles would go to the guarded Centre first: the block must still run Split.
TEST_F(Check, ARuleBlockRunsItsOwnRuleWhereAGuardedRuleOfItsSizeComesFirst) {
  const std::string file = write("chain.rules", std::string("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n") +
                                                    "rule Centre <A B C> when area > 0 { node m = centroid(A, B, C)  "
                                                    "face A B m  face B C m  face C A m }\n" +
                                                    kHalvingRule + "expect rule T { 2 triangles }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("  ok    rule T (" + file + "): 2 triangles"), std::string::npos) << out;
}

// A rule for any polygon is applied to the size named, even one no face of the run has (the
// octagon), and even where a rule of that size takes the faces (the quad).
TEST_F(Check, ARuleForAnyPolygonIsAppliedToARegularPolygonOfTheSizeItsBlockNames) {
  const std::string file =
      write("fan.rules", std::string("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n") +
                             "rule Fan <P...> { node c = centroid(P...)  for i { face P[i] P[i+1] c } }\n"
                             "rule Q <A B C D> { face A B C D }\n"
                             "expect rule Fan <3> { 3 triangles, 4 nodes, tiles }\n"
                             "expect rule Fan <8> { 8 triangles, tiles }\n"
                             "expect rule Fan <4> { 4 triangles }\n"
                             "expect rule Fan <5> { 4 triangles }\n"
                             "expect rule Q <4> { 1 quad }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("  ok    rule Fan <3> (" + file + "): 3 triangles, 4 nodes, tiles"), std::string::npos) << out;
  EXPECT_NE(out.find("  ok    rule Fan <8> (" + file + "): 8 triangles, tiles"), std::string::npos) << out;
  EXPECT_NE(out.find("  ok    rule Fan <4> (" + file + "): 4 triangles"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ":7:23: error: rule Fan <5> makes 5 triangles, not 4\n"), std::string::npos) << out;
  EXPECT_NE(out.find("  ok    rule Q (" + file + "): 1 quad"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ": 5 expectations, 4 passed, 1 failed"), std::string::npos) << out;
}

TEST_F(Check, AWrongCountFailsWithALocatedErrorAndANonZeroExit) {
  const std::string file = write("wrong.rules", std::string("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n") +
                                                    kHalvingRule + "expect generation 2 { 5 triangles, 2 quads }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("  FAIL  generation 2: 5 triangles, 2 quads"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ":3:23: error: generation 2 has 4 triangles, not 5\n"
                            "  expect generation 2 { 5 triangles, 2 quads }\n"
                            "                        ^"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find(file + ":3:36: error: generation 2 has 0 quads, not 2"), std::string::npos) << out;
}

// Counts of all faces and of nodes are checked too, each failure at its own place.
TEST_F(Check, WrongCountsOfAllFacesAndOfNodesFailEachAtItsPlace) {
  const std::string file =
      write("counts.rules", std::string("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n") + kHalvingRule +
                                "expect rule T { 3 faces, 5 nodes }\n"
                                "expect generation 3 { 9 faces, 30 nodes }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find(file + ":3:17: error: rule T makes 2 faces, not 3"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ":3:26: error: rule T makes 4 nodes per application, not 5"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ":4:23: error: generation 3 has 8 faces, not 9"), std::string::npos) << out;
  EXPECT_NE(out.find(file + ":4:32: error: generation 3 has 31 nodes (the seed's allNodes), not 30"), std::string::npos)
      << out;
  EXPECT_NE(out.find(file + ": 2 expectations, 0 passed, 2 failed"), std::string::npos) << out;
}

TEST_F(Check, ASizeTheBlockDoesNotNameMustBeAbsent) {
  const std::string file =
      write("unnamed.rules", std::string(kHalvingRule) +
                                 "rule Q <A B C D> { node m = mid(A, B)  face A m D  face m B C D }\n"
                                 "expect rule Q { 1 quad }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("error: rule Q also makes 1 triangle, which this block does not name"), std::string::npos) << out;
}

TEST_F(Check, ChildrenThatOverlapOrRunClockwiseDoNotTile) {
  const std::string file = write("fold.rules",
                                 "rule T <A B C> { node m = mid(B, C)  face m A B  face m A C }\n"
                                 "expect rule T { 2 triangles, tiles }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find(":2:30: error: child 2 (a triangle) runs clockwise on the regular triangle"), std::string::npos)
      << out;
}

// Counts that hold do not make a rule right whose points overflow float32: each such rule and
// generation fails at its expectation.
TEST_F(Check, ARuleOrGenerationWhoseFacesHaveInfiniteCoordinatesFailsThoughItsCountsHold) {
  const std::string file = write("overflow.rules",
                                 "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
                                 "rule T <A B C> { node m = mid(B, C) + 3e38  node n = mid(m, m) + 3e38"
                                 "  face n A B  face n C A }\n"
                                 "expect rule T { 2 triangles, 5 nodes }\n"
                                 "expect generation 1 { 2 triangles, 8 nodes }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find(":3:1: error: rule T makes 2 faces with NaN or infinite coordinates on a regular triangle"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find(":4:1: error: generation 1 has 2 faces with NaN or infinite coordinates"), std::string::npos)
      << out;
  EXPECT_NE(out.find(file + ": 2 expectations, 0 passed, 2 failed"), std::string::npos) << out;
}

TEST_F(Check, ChildrenThatLeaveGapsDoNotTile) {
  const std::string file = write("gap.rules",
                                 "rule T <A B C> { node a = mid(A, B)  node b = mid(B, C)  node c = mid(C, A)"
                                 "  face A a c  face a B b  face c b C }\n"
                                 "expect rule T { 3 triangles, tiles }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("error: the children's areas add up to 0.75 of the parent's area: they leave gaps in it"),
            std::string::npos)
      << out;
}

TEST_F(Check, AFileThatExpectsNothingFailsRatherThanPassingEmpty) {
  const std::string file = write("none.rules", kHalvingRule);
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("the file expects nothing"), std::string::npos) << out;
}

TEST_F(Check, ImportedRulesAreCheckedWithTheArgumentsOfTheImport) {
  write("lib.rules",
        "param w = 0.5\nrule T <A B C> { node m = edge(B, C, w)  face m A B  face m C A }\n"
        "expect rule T { 2 triangles, 4 nodes, tiles }\n");
  // w = 1.5 puts the cut outside the edge: the children fold over, and the library's own
  // expectation, checked for this use, says so.
  const std::string file = write("use.rules", "import T from \"lib.rules\" (w = 1.5)\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("FAIL  rule T (" + dir_.path("lib.rules") + ")"), std::string::npos) << out;
  EXPECT_NE(out.find(dir_.path("lib.rules") + ":3:39: error: child"), std::string::npos) << out;
}

TEST_F(Check, AGenerationBeyondMaxFacesIsRefusedBeforeAnyWork) {
  const std::string file = write("big.rules", std::string("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n") +
                                                  kHalvingRule + "expect generation 40 { 1 face }\n");
  int status;
  const std::string out = check(file, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("generation 24 has 16,777,216 faces, more than --max-faces 10000000; raise it to check it"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace anygeo
