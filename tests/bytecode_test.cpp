// The compiler's output for small rules, as opcode sequences: one fused instruction per
// construction, constants folded only when they are constants, operand order kept.
#include <gtest/gtest.h>

#include "compiler/disassembler.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

std::vector<Op> opcodes(const std::vector<std::uint32_t>& code) {
  std::vector<Op> ops;
  for (std::size_t pc = 0; pc < code.size();) {
    const Op op = static_cast<Op>(code[pc]);
    ops.push_back(op);
    pc += instruction_length(op, &code[pc + 1]);
  }
  return ops;
}
std::vector<Op> opcodes(const RuleProgram& p) { return opcodes(p.code); }

const RuleProgram& only_rule(const Subdivision& s) { return s.rules.at(0); }

TEST(Bytecode, AnEdgePointWithAConstantWeightAndShiftIsOneEdgeAndOneShift) {
  auto s = test::compile_text("rule T <A B C> { node ab = edge(A, B, 0.25) + 0.5  face A ab C }");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::EDGEK, Op::SHIFTZK, Op::EMIT}));
  EXPECT_EQ(only_rule(s).constants, (std::vector<float>{0.25f, 0.5f}));
}

TEST(Bytecode, TheSeedsShiftIsOneLengthDividedInstructionAndFusesIntoTheCentroid) {
  auto s =
      test::compile_text("rule T <A B C> { let s = length_xy(A) / 10  node c = centroid(A, B, C) + s  face A B c }");
  const RuleProgram& rule = only_rule(s);
  EXPECT_EQ(opcodes(rule), (std::vector<Op>{Op::LENGTH_XY_DIVK, Op::CENTROIDS, Op::EMIT}));
  EXPECT_EQ(rule.constants, (std::vector<float>{10.0f}));
  EXPECT_EQ(rule.code[1], rule.code[6]);  // the quotient's register is the shift the centroid adds
  EXPECT_EQ(rule.register_names[rule.code[1]], "s");
  EXPECT_EQ(rule.instruction_lines.size(), 3u);
}

TEST(Bytecode, ALengthThatIsNamedOrDividedByARegisterStaysItsOwnInstruction) {
  auto named = test::compile_text(
      "rule T <A B C> { let t = length_xy(A)  let s = t / 10  let u = t * 2\n"
      "  node c = centroid(A, B, C) + s  node d = centroid(A, B) + u  face A c d }");
  EXPECT_EQ(opcodes(only_rule(named)),
            (std::vector<Op>{Op::LENGTH_XY, Op::DIVK, Op::MULK, Op::CENTROIDS, Op::CENTROIDS, Op::EMIT}));
  auto by_register = test::compile_text(
      "rule T <A B C> { let s = length_xy(A) / length(B)  node c = centroid(A, B, C) + s  face A B c }");
  EXPECT_EQ(opcodes(only_rule(by_register)),
            (std::vector<Op>{Op::LENGTH_XY, Op::LENGTH, Op::DIV, Op::CENTROIDS, Op::EMIT}));
  auto multiplied =
      test::compile_text("rule T <A B C> { let s = length_xy(A) * 10  node c = centroid(A, B, C) + s  face A B c }");
  EXPECT_EQ(opcodes(only_rule(multiplied)), (std::vector<Op>{Op::LENGTH_XY, Op::MULK, Op::CENTROIDS, Op::EMIT}));
}

TEST(Bytecode, ParameterArithmeticIsFoldedInFloat32AndEmitsNoCode) {
  auto s = test::compile_text("param w = 0.33\nrule T <A B C> { let v = 1 - w  node p = edge(A, B, v)  face A p C }");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::EDGEK, Op::EMIT}));
  EXPECT_EQ(only_rule(s).constants, (std::vector<float>{1.0f - 0.33f}));
}

TEST(Bytecode, AConstantOnTheLeftKeepsTheOperandOrderOfSubtractionAndDivision) {
  auto s = test::compile_text(
      "rule T <A B C> { let a = 1 - A.x  let b = 2 / A.y  let c = 3 + A.z  let d = 4 * A.x\n"
      "  node p = point(a + b, c, d)  face A p C }");
  EXPECT_EQ(opcodes(only_rule(s)),
            (std::vector<Op>{Op::KSUB, Op::KDIV, Op::ADDK, Op::MULK, Op::ADD, Op::MOVE, Op::MOVE, Op::MOVE, Op::EMIT}));
}

TEST(Bytecode, AWeightKnownOnlyPerFaceUsesTheRegisterFormOfEdge) {
  auto s = test::compile_text("rule T <A B C> { let w = A.x * 0.5  node p = edge(A, B, w)  face A p C }");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::MULK, Op::EDGE, Op::EMIT}));
}

TEST(Bytecode, EveryCornerOfEveryChildIsAHomeOrderedByRegisterThenChild) {
  auto s = test::compile_text(
      "rule T <A B C> { node m = mid(A, B)  aux n = mid(B, C)  node p = mid(n, C)\n"
      "  face A m C  face m B p  face p C A }");
  const RuleProgram& rule = only_rule(s);
  // Corners are stored into their children's slots too; n, auxiliary, has none.
  struct Seen {
    std::uint32_t reg, child, corner;
    bool operator==(const Seen&) const = default;
  };
  std::vector<Seen> homes;
  for (const NodeHome& h : rule.homes) homes.push_back({h.reg, h.child, h.corner});
  const std::uint32_t a = 0, b = 3, c = 6, m = 9, p = 15;
  EXPECT_EQ(homes,
            (std::vector<Seen>{
                {a, 0, 0}, {a, 2, 2}, {b, 1, 1}, {c, 0, 2}, {c, 2, 1}, {m, 0, 1}, {m, 1, 0}, {p, 1, 2}, {p, 2, 0}}));
  EXPECT_EQ(rule.register_names[p], "p.x");
}

TEST(Bytecode, TwoShiftedPointsOnOneEdgeAreOneInstructionAndOthersStayApart) {
  auto s = test::compile_text(
      "rule T <A B C> { let s = length_xy(A) / 10\n"
      "  node ab1 = edge(A, B, 0.66) + s  node ab2 = edge(A, B, 0.33) + s\n"
      "  node bc1 = edge(B, C, 0.66) + s  node ca1 = edge(C, A, 0.66) + s\n"
      "  face ab1 ab2 C  face bc1 ca1 A }");
  EXPECT_EQ(opcodes(only_rule(s)),
            (std::vector<Op>{Op::LENGTH_XY_DIVK, Op::EDGEKS2, Op::EDGEKS, Op::EDGEKS, Op::EMIT, Op::EMIT}));
  const RuleProgram& rule = only_rule(s);
  EXPECT_EQ(rule.instruction_lines.size(), 6u);
  EXPECT_EQ(rule.instruction_lines[1], 2u);  // the pair keeps the first's line
  EXPECT_EQ(rule.instruction_lines[2], 3u);
}

TEST(Bytecode, MidpointsAndCopiesAreCentroidAndCopy) {
  auto s = test::compile_text("rule T <A B C> { node m = mid(A, B)  node c = C + 1  face A m c }");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::CENTROID, Op::COPY, Op::SHIFTZK, Op::EMIT}));
  EXPECT_EQ(only_rule(s).children_by_size[3], 1);
  EXPECT_EQ(only_rule(s).nodes_per_application, 5);
}

TEST(Bytecode, ACommandLineDefineReplacesAParameterAndWhatDependsOnIt) {
  auto s = test::compile_text("param w = 0.5\nparam v = w * 2\nrule T <A B C> { node p = edge(A, B, v)  face A p C }",
                              {{"w", 0.25f}});
  EXPECT_EQ(only_rule(s).constants, (std::vector<float>{0.5f}));
}

TEST(Bytecode, TheDisassemblyNamesEveryOperand) {
  auto s =
      test::compile_text("rule T <A B C> { let s = length_xy(A) / 10  node ab = edge(A, B, 0.66) + s  face A ab C }");
  const std::string text = disassemble(s);
  EXPECT_NE(text.find("rule T (3 corners)"), std::string::npos) << text;
  EXPECT_NE(text.find("LENGTH_XY_DIVK r9 n0 k0                 ; s A 10"), std::string::npos) << text;
  EXPECT_NE(text.find("EDGEKS         n10 n0 n3 k1 r9          ; ab A B 0.66 s"), std::string::npos) << text;
  EXPECT_NE(text.find("EMIT           #3 n0 n10 n6             ; #3 A ab C"), std::string::npos) << text;
}

// Rules that choose: guards, per-face values, labels, materials and the chains of rules by size.

TEST(Bytecode, AGuardIsCodeOfItsOwnOverTheRulesRegistersLeavingOneOrZero) {
  auto s = test::compile_text("rule Q <A B C D> when area > 0.001 and not (generation >= 6) { face A B C D }");
  const RuleProgram& q = only_rule(s);
  ASSERT_TRUE(q.guarded());
  EXPECT_EQ(opcodes(q.guard_code), (std::vector<Op>{Op::MEASURE, Op::GTK, Op::GENERATION, Op::GEK, Op::NOT, Op::AND}));
  EXPECT_EQ(q.guard_lines.size(), 6u);
  EXPECT_EQ(opcodes(q), (std::vector<Op>{Op::EMIT}));
  EXPECT_EQ(q.guard_result, static_cast<std::uint32_t>(q.register_count - 1));
  EXPECT_EQ(q.constants, (std::vector<float>{0.001f, 6.0f}));
  EXPECT_EQ(s.rule(4), nullptr);  // a guarded size is not the seed's dispatch
  EXPECT_EQ(s.rules_for_size[4], (std::vector<std::uint32_t>{0}));
}

TEST(Bytecode, AParenthesisOpensAnExpressionWhereAnOperatorFollowsItAndAConditionElsewhere) {
  auto s = test::compile_text("rule T <A B C> when (A.x + A.y) * 2 < 1 or (A.x < 0) { face A B C }");
  EXPECT_EQ(opcodes(only_rule(s).guard_code), (std::vector<Op>{Op::ADD, Op::MULK, Op::LTK, Op::LTK, Op::OR}));
}

TEST(Bytecode, AComparisonWithAConstantIsOneInstructionAndAConstantOnTheLeftMirrorsIt) {
  auto s = test::compile_text("rule T <A B C> when 0.5 > A.x and 2 <= A.y and 1 != A.z { face A B C }");
  const RuleProgram& t = only_rule(s);
  EXPECT_EQ(opcodes(t.guard_code), (std::vector<Op>{Op::LTK, Op::GEK, Op::AND, Op::NEK, Op::AND}));
  EXPECT_EQ(t.guard_code[2], 0u);  // A.x, with 0.5 as the instruction's constant
  EXPECT_EQ(t.constants.at(t.guard_code[3]), 0.5f);
  // Run, it takes the faces the comparison as written takes: A.x below 0.5, A.y at least 2.
  const Subdivision run = test::compile_text(
      "start { face (0, 2, 0) (1, 0, 0) (0, 1, 0)  face (1, 2, 0) (2, 0, 0) (1, 1, 0)"
      "  face (0, 1.5, 0) (1, 0, 0) (0, 1, 0)  face (0, 2, 1) (1, 0, 0) (0, 1, 0) }\n"
      "rule T <A B C> when 0.5 > A.x and 2 <= A.y and 1 != A.z { face A B C }\n");
  test::CollectSink sink(1);
  test::run_vm(run, RunOptions{1, Unmatched::keep, 1}, sink);
  std::vector<std::uint32_t> rules;
  for (const auto& f : sink.faces) rules.push_back(f.rule);
  EXPECT_EQ(rules, (std::vector<std::uint32_t>{0, kStartShape, kStartShape, kStartShape}));
}

TEST(Bytecode, MeasureRunsOncePerCodeStreamAndItsThreeRegistersServeArePerimeterAndJaggedness) {
  auto s = test::compile_text(
      "rule T <A B C> when area < perimeter {\n"
      "  node m = edge(A, B, 0.5) + area * jaggedness\n  face A m C }");
  const RuleProgram& t = only_rule(s);
  EXPECT_EQ(opcodes(t.guard_code), (std::vector<Op>{Op::MEASURE, Op::LT}));
  EXPECT_EQ(opcodes(t), (std::vector<Op>{Op::MEASURE, Op::MUL, Op::EDGEKS, Op::EMIT}));
  EXPECT_EQ(t.code[1], t.guard_code[1]);  // the same three registers
  EXPECT_EQ(t.register_names[t.code[1] + 2], "jaggedness");
}

TEST(Bytecode, AConstantGuardFoldsAlwaysTrueToNoGuardAndAlwaysFalseToAZero) {
  auto s = test::compile_text(
      "param g = 3\nrule T <A B C> when corners == 3 and g > 2 { face A B C -> U }\n"
      "rule U <A B C> when g < 2 or not (g == 3) { face A B C }");
  EXPECT_FALSE(s.rules[0].guarded());
  ASSERT_TRUE(s.rules[1].guarded());
  EXPECT_EQ(opcodes(s.rules[1].guard_code), (std::vector<Op>{Op::LOADK}));
  EXPECT_EQ(s.rules[1].constants.at(s.rules[1].guard_code[2]), 0.0f);
}

TEST(Bytecode, LabelledChildrenRecordTheirRuleKeepTheirIndexCountingDroppedFacesAndNameTheirMaterial) {
  auto s = test::compile_text(
      "rule Q <A B C D> {\n  node c = centroid(A, B, C, D)\n"
      "  face A B c -> Frame material \"brass\"\n  face B C c -> keep\n  face C D c -> drop\n"
      "  face D A c material \"iron\"\n}\nrule Frame <A B C> { face A B C material \"brass\" }");
  const RuleProgram& q = s.rules[0];
  EXPECT_EQ(opcodes(q), (std::vector<Op>{Op::CENTROID, Op::EMIT, Op::EMIT, Op::EMIT}));
  ASSERT_EQ(q.children.size(), 3u);
  EXPECT_EQ(q.children[0].target, 1u);
  EXPECT_EQ(q.children[1].target, kKept);
  EXPECT_EQ(q.children[2].target, kBySize);
  EXPECT_EQ(q.children[0].index, 0u);
  EXPECT_EQ(q.children[1].index, 1u);
  EXPECT_EQ(q.children[2].index, 3u);
  EXPECT_EQ(q.children[0].material, 1u);
  EXPECT_EQ(q.children[1].material, kInheritMaterial);
  EXPECT_EQ(q.children[2].material, 2u);
  EXPECT_EQ(q.children_by_size[3], 3);
  EXPECT_EQ(s.rules[1].children[0].material, 1u);
  EXPECT_EQ(s.materials, (std::vector<std::string>{"", "brass", "iron"}));
  EXPECT_TRUE(s.attributes.targets);
  EXPECT_TRUE(s.attributes.materials);
  EXPECT_FALSE(s.attributes.indices);
  EXPECT_FALSE(s.attributes.paths);
  const std::string text = disassemble(s);
  EXPECT_NE(text.find("labelled: face 1 -> Frame material \"brass\", face 2 -> keep, face 4 material \"iron\"\n"),
            std::string::npos)
      << text;
}

TEST(Bytecode, RandomStreamsAreImmediatesAndIndexAndRandomAskForTheirPlanes) {
  auto s =
      test::compile_text("rule T <A B C> { node m = edge(A, B, random(2)) + random + random(0) + index  face A m C }");
  const RuleProgram& t = only_rule(s);
  EXPECT_EQ(opcodes(t),
            (std::vector<Op>{Op::RANDOM, Op::ADD, Op::INDEX, Op::ADD, Op::RANDOM, Op::EDGE, Op::SHIFTZ, Op::EMIT}));
  EXPECT_TRUE(s.attributes.indices);
  EXPECT_TRUE(s.attributes.paths);
  EXPECT_FALSE(s.attributes.targets);
  EXPECT_FALSE(test::compile_text("rule T <A B C> { node m = edge(A, B, random)  face A m C }").attributes.indices);
  EXPECT_FALSE(test::compile_text("rule T <A B C> when index == 0 { face A B C }").attributes.paths);
}

TEST(Bytecode, AUsersOwnNameShadowsAPerFaceValueOfTheSameSpelling) {
  auto s = test::compile_text(
      "param area = 2\nrule T <A B C> { let generation = A.x  node p = edge(A, B, area / 4) + generation  face A p C "
      "}");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::EDGEKS, Op::EMIT}));
  EXPECT_EQ(only_rule(s).constants, (std::vector<float>{0.5f}));
}

TEST(Bytecode, ASizesChainIsItsGuardedRulesBeforeTheFallbackThenTheFallback) {
  auto s = test::compile_text(
      "rule G1 <A B C D> when area > 1 { face A B C D -> U }\n"
      "default rule D <A B C D> when area > 0.5 { face A B C D -> G2 }\n"
      "rule G2 <A B C D> when area > 0.1 { face A B C D }\n"
      "rule U <A B C D> { face A B C D }\n"
      "rule T1 <A B C> when random < 0.5 { face A B C }\n"
      "rule T2 <A B C> when random < 0.5 { face A B C }\n"
      "rule P <A B C D E> { face A B C D E }");
  EXPECT_EQ(s.rules_for_size[4], (std::vector<std::uint32_t>{0, 1}));
  EXPECT_TRUE(s.rules[1].is_default);
  EXPECT_EQ(s.rules_for_size[3], (std::vector<std::uint32_t>{4, 5}));  // no fallback: every guarded rule
  EXPECT_EQ(s.rule(5), &s.rules[6]);
}

TEST(Bytecode, AGuardOfARuleForAnyPolygonIsCompiledForEachSizeAsTheGuardWrittenForThatSize) {
  const std::string start = "start { face (0, 0, 0) (1, 0, 0) (1, 1, 0) (0, 1, 0) }\n";
  auto any = test::compile_text(start +
                                "rule Fan <P...> when area > 0.01 * n and P[1].y >= P[-1].y {\n"
                                "  node c = centroid(P...)  for i { face P[i] P[i+1] c } }");
  auto written =
      test::compile_text(start +
                         "rule Fan <A B C D> when area > 0.01 * 4 and B.y >= D.y {\n"
                         "  node c = centroid(A, B, C, D)  face A B c  face B C c  face C D c  face D A c }");
  const RuleProgram* four = nullptr;
  for (const RuleProgram& p : any.rules) {
    ASSERT_TRUE(p.guarded()) << p.size;
    EXPECT_EQ(opcodes(p.guard_code), (std::vector<Op>{Op::MEASURE, Op::GTK, Op::GE, Op::AND})) << p.size;
    EXPECT_EQ(p.constants.at(p.guard_code[7]), 0.01f * static_cast<float>(p.size)) << p.size;
    if (p.size == 4) four = &p;
  }
  ASSERT_NE(four, nullptr);
  EXPECT_EQ(four->guard_code, only_rule(written).guard_code);
  EXPECT_EQ(four->code, only_rule(written).code);
  EXPECT_EQ(four->constants, only_rule(written).constants);
  EXPECT_NE(disassemble(any).find("rule Fan (4 corners, from <P...>) at test.rules:2: "), std::string::npos)
      << disassemble(any);
  EXPECT_NE(disassemble(any).find("  when: 4 instructions"), std::string::npos);
}

}  // namespace
}  // namespace anygeo
