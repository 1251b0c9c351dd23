// Rules for any polygon, `rule Fan <P...>`: compiled once per size as the rule written out for that
// size, instruction for instruction, and run like it.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>

#include <fmt/format.h>

#include "compiler/disassembler.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

const RuleProgram& program_of_size(const Subdivision& s, int size) {
  for (const RuleProgram& p : s.rules)
    if (p.size == size) return p;
  throw std::runtime_error("no rule of that size");
}

// What must be equal: the code words and constants, and what the scheduler reads of a rule;
// register names and source lines may differ.
void expect_same_program(const RuleProgram& a, const RuleProgram& b) {
  EXPECT_EQ(a.code, b.code);
  EXPECT_EQ(a.constants, b.constants);
  EXPECT_EQ(a.register_count, b.register_count);
  EXPECT_EQ(a.children_by_size, b.children_by_size);
  EXPECT_EQ(a.nodes_per_application, b.nodes_per_application);
  ASSERT_EQ(a.homes.size(), b.homes.size());
  for (std::size_t i = 0; i < a.homes.size(); ++i) {
    EXPECT_EQ(a.homes[i].reg, b.homes[i].reg);
    EXPECT_EQ(a.homes[i].size, b.homes[i].size);
    EXPECT_EQ(a.homes[i].child, b.homes[i].child);
    EXPECT_EQ(a.homes[i].corner, b.homes[i].corner);
  }
  ASSERT_EQ(a.children.size(), b.children.size());
  for (std::size_t i = 0; i < a.children.size(); ++i) EXPECT_EQ(a.children[i].index, b.children[i].index);
}

const std::string kQuad = "start { face (0, 0, 0) (1, 0, 0) (1, 1, 0) (0, 1, 0) }\n";

TEST(AnyPolygon, ARuleForAnyPolygonAtFourCornersCompilesToTheCodeOfTheRuleWrittenForFour) {
  const auto any = test::compile_text(kQuad + R"(param w = 0.3
rule Frame <P...> {
  node c = centroid(P...) + length_xy(P[0]) / 10
  for i {
    node e[i] = edge(P[i], P[i + 1], w) + distance(P[i], P[i - 1]) * P[i].z
    face P[i] e[i] c
  }
  face e...
})");
  const auto written = test::compile_text(kQuad + R"(param w = 0.3
rule Frame <A B C D> {
  node c = centroid(A, B, C, D) + length_xy(A) / 10
  node e0 = edge(A, B, w) + distance(A, D) * A.z
  face A e0 c
  node e1 = edge(B, C, w) + distance(B, A) * B.z
  face B e1 c
  node e2 = edge(C, D, w) + distance(C, B) * C.z
  face C e2 c
  node e3 = edge(D, A, w) + distance(D, C) * D.z
  face D e3 c
  face e0 e1 e2 e3
})");
  const RuleProgram& specialised = program_of_size(any, 4);
  EXPECT_TRUE(specialised.any_polygon);
  EXPECT_EQ(specialised.name, "Frame");
  expect_same_program(specialised, written.rules.at(0));
}

TEST(AnyPolygon, NIsTheCornerCountAndIndicesWrapAroundIt) {
  // Its triangles go to a rule of their own: at 3 corners, P[-3] is P[0] and the faces repeat corners.
  const auto any = test::compile_text(kQuad + R"(rule T <A B C> { face A B C }
rule Cut <P...> {
  node m = edge(P[n - 1], P[2 * n + 1], 1 / n)
  face P[0] P[-3] m
  face m P[n + 2] P[-1]
})");
  const auto written = test::compile_text(kQuad + R"(rule Cut <A B C D> {
  node m = edge(D, B, 1 / 4)
  face A B m
  face m C D
})");
  expect_same_program(program_of_size(any, 4), written.rules.at(0));
}

TEST(AnyPolygon, ARuleForAnyPolygonIsSpecialisedForEverySizeThatCompilesAndPrintsWhereItComesFrom) {
  const auto s = test::compile_text("rule Fan <P...> { node c = centroid(P...)  for i { face P[i] P[i+1] c } }");
  EXPECT_EQ(s.rules.size(), static_cast<std::size_t>(kMaxFaceSize - kMinFaceSize + 1));
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size) {
    ASSERT_NE(s.rule(size), nullptr) << size;
    EXPECT_EQ(s.rule(size)->size, size);
    EXPECT_EQ(s.rule(size)->source_rule, 0u);
  }
  EXPECT_NE(disassemble(s).find("rule Fan (5 corners, from <P...>) at "), std::string::npos);
}

TEST(AnyPolygon, AFixedSizeRuleTakesItsSizeAndTheRuleForAnyPolygonTheOthers) {
  const auto s = test::compile_text(kQuad + R"(rule Split <A B C D> { face A B C  face C D A }
rule Fan <P...> { node c = centroid(P...)  for i { face P[i] P[i+1] c } })");
  EXPECT_EQ(s.rule(4)->name, "Split");
  EXPECT_FALSE(s.rule(4)->any_polygon);
  EXPECT_EQ(s.rule(3)->name, "Fan");
  EXPECT_TRUE(s.rule(3)->any_polygon);
  EXPECT_EQ(s.rules.size(), static_cast<std::size_t>(kMaxFaceSize - kMinFaceSize + 1));
}

TEST(AnyPolygon, ASizeThatIsNotReachedIsLeftOutQuietlyWhenItsSpecialisationDoesNotCompile) {
  // Doubling the corners, a rule fails to compile from 33 corners on; from a triangle, the
  // hexagons it makes go to a rule of their own, so only 3 is reached.
  const std::string text =
      "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\nrule Hex <A B C D E F> { face A C E }\n"
      "rule Double <P...> { for i { node m[i] = mid(P[i], P[i+1]) }  face P... m... }\n";
  const auto s = test::compile_text(text);
  EXPECT_EQ(s.rule(3)->name, "Double");
  EXPECT_EQ(s.rule(6)->name, "Hex");
  EXPECT_EQ(s.rule(32)->name, "Double");
  EXPECT_EQ(s.rule(33), nullptr);
  EXPECT_EQ(test::diagnostics_of("d.rules", text), "");
}

const std::string kStart =
    "start {\n"
    "  face (0, 0, 0) (1, 0, 0) (0.5, 0.75, 0.25)\n"
    "  face (2, 0, 0) (3, 0, 0.5) (3.25, 1, 0) (2.5, 1.5, 0.125) (1.75, 1, 0)\n"
    "  face (4, 0, 0) (5, 0, 0) (5.7, 0.7, 0) (5.7, 1.7, 0.3) (5, 2.4, 0) (4, 2.4, 0) (3.3, 1.7, 0) (3.3, 0.7, 0.1)\n"
    "}\n";

TEST(AnyPolygon, AFanRunsOnEveryPolygonOfTheStartAsTheRulesWrittenForEachSizeDo) {
  const auto fan = compile_text("fan.rules", kStart +
                                                 "rule Fan <P...> { node c = centroid(P...) + length_xy(P[0]) / 10\n"
                                                 "  for i { face P[i] P[i+1] c } }\n");
  ASSERT_TRUE(fan.value) << fan.text;
  RunSettings settings;
  settings.generations = 2;
  settings.threads = 1;
  const RunReport report = run(*fan.value, settings);
  ASSERT_EQ(report.generations.size(), 3u);
  EXPECT_EQ(report.generations[1].faces, 3u + 5u + 8u);  // every n-gon gives n triangles
  EXPECT_EQ(report.generations[1].faces_by_size[3], 16u);
  EXPECT_EQ(report.generations[2].faces, 48u);
  EXPECT_EQ(report.generations[2].faces_by_size[3], 48u);

  const auto any = test::compile_text(kStart +
                                      "rule Fan <P...> { node c = centroid(P...) + length_xy(P[0]) / 10\n"
                                      "  for i { face P[i] P[i+1] c } }\n");
  const auto written = test::compile_text(kStart + R"(
rule T <A B C> { node c = centroid(A, B, C) + length_xy(A) / 10  face A B c  face B C c  face C A c }
rule Pent <A B C D E> { node c = centroid(A, B, C, D, E) + length_xy(A) / 10
  face A B c  face B C c  face C D c  face D E c  face E A c }
rule Oct <A B C D E F G H> { node c = centroid(A, B, C, D, E, F, G, H) + length_xy(A) / 10
  face A B c  face B C c  face C D c  face D E c  face E F c  face F G c  face G H c  face H A c }
)");
  for (int generation = 1; generation <= 2; ++generation) {
    const auto faces = test::sorted(test::run_generation(any, generation));
    EXPECT_EQ(faces, test::sorted(test::run_generation(written, generation))) << generation;
  }
  // The octagon's first triangle: its corners 0 and 1, then the centroid raised by |corner 0|/10.
  const auto first = test::run_generation(any, 1);
  const auto octagon = std::find_if(first.begin(), first.end(), [](const test::FaceRecord& f) {
    return std::bit_cast<float>(f[1]) == 4.0f && std::bit_cast<float>(f[4]) == 5.0f;
  });
  ASSERT_NE(octagon, first.end());
  const float cx = (4.0f + 5.0f + 5.7f + 5.7f + 5.0f + 4.0f + 3.3f + 3.3f) / 8;
  EXPECT_EQ(std::bit_cast<float>((*octagon)[7]), cx);
  EXPECT_EQ(std::bit_cast<float>((*octagon)[9]), (0.3f + 0.1f) / 8 + 4.0f / 10);
}

// With rules that choose: guards, labels, keep, drop, materials and default among `<P...>` rules.

const RuleProgram& specialisation(const Subdivision& s, const std::string& name, int size) {
  for (const RuleProgram& p : s.rules)
    if (p.name == name && p.size == size) return p;
  throw std::runtime_error("no such specialisation");
}

TEST(AnyPolygon, AFixedRuleLabellingAChildToARuleForAnyPolygonSendsItToTheSpecialisationForTheChildsSize) {
  // Sizes 3 and 4 have fixed rules: Fan's specialisations for them exist only for the labels.
  const auto s = test::compile_text(kQuad + R"(rule Q <A B C D> {
  node c = centroid(A, B, C, D)
  face A B c -> Fan
  face B C D c -> Fan
  face C D c
}
rule T <A B C> { face A B C }
rule Fan <P...> { node c = centroid(P...)  for i { face P[i] P[i+1] c } })");
  const RuleProgram& q = s.rules[0];
  ASSERT_EQ(q.children.size(), 3u);
  EXPECT_EQ(q.children[0].target, specialisation(s, "Fan", 3).id);
  EXPECT_EQ(q.children[1].target, specialisation(s, "Fan", 4).id);
  EXPECT_TRUE(s.rules[q.children[1].target].any_polygon);
  EXPECT_EQ(q.children[2].target, kBySize);
  EXPECT_EQ(s.rules_for_size[3], (std::vector<std::uint32_t>{1}));  // T's; Fan for 3 only by label
  EXPECT_EQ(s.rules_for_size[4], (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(s.rule(5)->name, "Fan");
  EXPECT_NE(disassemble(s).find("labelled: face 1 -> Fan, face 2 -> Fan\n"), std::string::npos);
}

TEST(AnyPolygon, KeepDropLabelsAndMaterialsOnFacesInALoopSurviveUnrolling) {
  const auto s = test::compile_text(kQuad + R"(rule Q <A B C D> { face A B C D }
rule Fan <P...> {
  node c = centroid(P...)
  for i { face P[i] P[i+1] c -> keep material "x"  face P[i] c P[i+1] -> drop }
  face P... material "y" -> Fan
})");
  const RuleProgram& fan = specialisation(s, "Fan", 5);
  ASSERT_EQ(fan.children.size(), 6u);
  for (std::uint32_t k = 0; k < 5; ++k) {
    EXPECT_EQ(fan.children[k].target, kKept) << k;
    EXPECT_EQ(fan.children[k].material, 1u) << k;
    EXPECT_EQ(fan.children[k].index, 2 * k) << k;  // the dropped faces keep their places
  }
  EXPECT_EQ(fan.children[5].target, fan.id);  // a pentagon to Fan for five corners: itself
  EXPECT_EQ(fan.children[5].material, 2u);
  EXPECT_EQ(fan.children[5].index, 10u);
  EXPECT_EQ(fan.children_by_size[3], 5);
  EXPECT_EQ(s.materials, (std::vector<std::string>{"", "x", "y"}));
}

// A rule of three corners that makes a 33-gon, which a doubling rule for any polygon cannot take.
std::string makes_a_33_gon(const std::string& label) {
  std::string mids, corners;
  for (int k = 1; k <= 30; ++k) {
    mids += fmt::format("  node m{} = edge(A, B, {})\n", k, k / 31.0);
    corners += fmt::format(" m{}", k);
  }
  return "start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\nrule T <A B C> {\n" + mids + "  face A" + corners + " B C -> " +
         label + "\n  face A B C\n}\nrule Double <P...> { for i { node m[i] = mid(P[i], P[i+1]) }  face P... m... }\n";
}

TEST(AnyPolygon, AKeptChildsSizeIsReachedAndADroppedChildsIsNot) {
  // Dropped, the 33-gon is never made: no error for it, and Double, which only it would reach, is
  // said to be reached by nothing.
  const std::string dropped = test::diagnostics_of("drop.rules", makes_a_33_gon("drop"));
  EXPECT_EQ(dropped.find("error:"), std::string::npos) << dropped;
  EXPECT_NE(dropped.find("warning: rule Double is never reached from the start shape"), std::string::npos) << dropped;
  EXPECT_NE(test::diagnostics_of("keep.rules", makes_a_33_gon("keep")).find("error:"), std::string::npos);
}

TEST(AnyPolygon, RulesForAnyPolygonFormAChainGuardedOnesBeforeTheDefault) {
  const auto s = test::compile_text(kQuad + R"(rule Q <A B C D> { face A B C D }
rule Big <P...> when area > 1 { face P... }
default rule Fan <P...> { node c = centroid(P...)  for i { face P[i] P[i+1] c } }
rule Ring <P...> { for i { node m[i] = mid(P[i], P[i+1]) }  face m... -> Big })");
  for (int size : {3, 5, 64}) {
    const std::vector<std::uint32_t> chain{specialisation(s, "Big", size).id, specialisation(s, "Fan", size).id};
    EXPECT_EQ(s.rules_for_size[size], chain) << size;
  }
  EXPECT_TRUE(specialisation(s, "Fan", 5).is_default);
  EXPECT_TRUE(specialisation(s, "Big", 5).guarded());
  EXPECT_EQ(s.rules_for_size[4], (std::vector<std::uint32_t>{0}));
  EXPECT_THROW(specialisation(s, "Ring", 5), std::runtime_error);  // reached by no label nor size
}

}  // namespace
}  // namespace anygeo
