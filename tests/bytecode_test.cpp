// The compiler's output for small rules, as opcode sequences: one fused instruction per
// construction, constants folded only when they are constants, operand order kept.
#include <gtest/gtest.h>

#include "compiler/disassembler.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

std::vector<Op> opcodes(const RuleProgram& p) {
  std::vector<Op> ops;
  for (std::size_t pc = 0; pc < p.code.size();) {
    const Op op = static_cast<Op>(p.code[pc]);
    ops.push_back(op);
    pc += instruction_length(op, &p.code[pc + 1]);
  }
  return ops;
}

const RuleProgram& only_rule(const Subdivision& s) { return s.rules.at(0); }

TEST(Bytecode, AnEdgePointWithAConstantWeightAndShiftIsOneEdgeAndOneShift) {
  auto s = test::compile_text("rule T <A B C> { node ab = edge(A, B, 0.25) + 0.5  face A ab C }");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::EDGEK, Op::SHIFTZK, Op::EMIT}));
  EXPECT_EQ(only_rule(s).constants, (std::vector<float>{0.25f, 0.5f}));
}

TEST(Bytecode, TheSeedsShiftIsALengthThenADivisionAndFusesIntoTheCentroid) {
  auto s = test::compile_text("rule T <A B C> { let s = length_xy(A) / 10  node c = centroid(A, B, C) + s  face A B c }");
  EXPECT_EQ(opcodes(only_rule(s)), (std::vector<Op>{Op::LENGTH_XY, Op::DIVK, Op::CENTROIDS, Op::EMIT}));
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

TEST(Bytecode, ANodeThatIsAFaceCornerIsBuiltInItsFirstChildsSlot) {
  auto s = test::compile_text("rule T <A B C> { node m = mid(A, B)  aux n = mid(B, C)  node p = mid(n, C)\n"
                              "  face A m C  face m B p  face p C A }");
  const auto& homes = only_rule(s).homes;
  ASSERT_EQ(homes.size(), 2u);  // m and p; n is auxiliary, the corners are read in place
  EXPECT_EQ(homes[0].child, 0u);
  EXPECT_EQ(homes[0].corner, 1u);
  EXPECT_EQ(homes[1].child, 1u);
  EXPECT_EQ(homes[1].corner, 2u);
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
  auto s = test::compile_text("rule T <A B C> { let s = length_xy(A) / 10  node ab = edge(A, B, 0.66) + s  face A ab C }");
  const std::string text = disassemble(s);
  EXPECT_NE(text.find("rule T (3 corners)"), std::string::npos) << text;
  EXPECT_NE(text.find("EDGEKS       n11 n0 n3 k1 r10         ; ab A B 0.66 s"), std::string::npos) << text;
  EXPECT_NE(text.find("EMIT         #3 n0 n11 n6             ; #3 A ab C"), std::string::npos) << text;
}

}  // namespace
}  // namespace anygeo
