// The bytecode's instruction set, declared once: this table feeds the opcode enum, the names and
// operand formats used by the disassembler, and the interpreter's dispatch (runtime/vm.cpp).
//
// Every register holds one float per lane of the batch being run. A node occupies three
// consecutive registers (x, y, z); the first 3*n registers of a rule with n corners are its
// corners, read in place from the input batch.
//
// Operand format letters: r a register, n a node (its first register), k a constant's index,
// i an immediate integer, '*' a count followed by that many nodes.
//
// Conditions (a rule's guard) are registers holding 1 where true and 0 where false, so that a
// guard is computed over the whole batch like any scalar; the runtime then partitions the lanes.
#pragma once

#include <cstdint>
#include <string_view>

namespace anygeo {

// X(name, operands, meaning)
#define ANYGEO_OPCODES(X)                                                            \
  X(LOADK, "rk", "r = k")                                                            \
  X(MOVE, "rr", "r = a")                                                             \
  X(NEG, "rr", "r = -a")                                                             \
  X(SQRT, "rr", "r = sqrt(a)")                                                       \
  X(ADD, "rrr", "r = a + b")                                                         \
  X(SUB, "rrr", "r = a - b")                                                         \
  X(MUL, "rrr", "r = a * b")                                                         \
  X(DIV, "rrr", "r = a / b")                                                         \
  X(ADDK, "rrk", "r = a + k")                                                        \
  X(SUBK, "rrk", "r = a - k")                                                        \
  X(MULK, "rrk", "r = a * k")                                                        \
  X(DIVK, "rrk", "r = a / k")                                                        \
  X(KSUB, "rkr", "r = k - a")                                                        \
  X(KDIV, "rkr", "r = k / a")                                                        \
  X(LENGTH, "rn", "r = sqrt(N.x*N.x + N.y*N.y + N.z*N.z)")                           \
  X(LENGTH_XY, "rn", "r = sqrt(N.x*N.x + N.y*N.y)")                                  \
  X(LENGTH_XY_DIVK, "rnk", "LENGTH_XY, then r = r / k, in one pass")                 \
  X(DISTANCE, "rnn", "r = sqrt((M.x-N.x)^2 + (M.y-N.y)^2 + (M.z-N.z)^2)")            \
  X(DISTANCE_XY, "rnn", "r = sqrt((M.x-N.x)^2 + (M.y-N.y)^2)")                       \
  X(COPY, "nn", "N = M")                                                             \
  X(EDGE, "nnnr", "N = w*A + (1-w)*B, per coordinate, w a register")                 \
  X(EDGEK, "nnnk", "N = w*A + (1-w)*B, per coordinate, w a constant")                \
  X(EDGEKS, "nnnkr", "EDGEK, then N.z = N.z + s, in one pass")                       \
  X(EDGEKS2, "nnnnkkr", "EDGEKS into N with weight k and into M with weight l")      \
  X(CENTROID, "n*", "N = (A + B + ...)/count, per coordinate, summed left to right") \
  X(CENTROIDS, "nr*", "CENTROID, then N.z = N.z + s, in one pass")                   \
  X(SHIFTZ, "nr", "N.z = N.z + s")                                                   \
  X(SHIFTZK, "nk", "N.z = N.z + k")                                                  \
  X(LT, "rrr", "r = a < b ? 1 : 0")                                                  \
  X(LE, "rrr", "r = a <= b ? 1 : 0")                                                 \
  X(GT, "rrr", "r = a > b ? 1 : 0")                                                  \
  X(GE, "rrr", "r = a >= b ? 1 : 0")                                                 \
  X(EQ, "rrr", "r = a == b ? 1 : 0")                                                 \
  X(NE, "rrr", "r = a != b ? 1 : 0")                                                 \
  X(LTK, "rrk", "r = a < k ? 1 : 0")                                                 \
  X(LEK, "rrk", "r = a <= k ? 1 : 0")                                                \
  X(GTK, "rrk", "r = a > k ? 1 : 0")                                                 \
  X(GEK, "rrk", "r = a >= k ? 1 : 0")                                                \
  X(EQK, "rrk", "r = a == k ? 1 : 0")                                                \
  X(NEK, "rrk", "r = a != k ? 1 : 0")                                                \
  X(AND, "rrr", "r = a and b (conditions: 1 or 0)")                                  \
  X(OR, "rrr", "r = a or b (conditions: 1 or 0)")                                    \
  X(NOT, "rr", "r = not a (a condition: 1 or 0)")                                    \
  X(GENERATION, "r", "r = the generation of the faces being subdivided (0: start)")  \
  X(MEASURE, "rrr", "area, perimeter, jaggedness of the face, as --stats has them")  \
  X(INDEX, "r", "r = the face's position among its parent's face statements")        \
  X(RANDOM, "ri", "r = uniform in [0, 1) from the face's path hash, stream i")       \
  X(EMIT, "*", "append the face (A B ...) to the next generation's batch of its size")

enum class Op : std::uint8_t {
#define ANYGEO_OPCODE_ENUM(name, operands, meaning) name,
  ANYGEO_OPCODES(ANYGEO_OPCODE_ENUM)
#undef ANYGEO_OPCODE_ENUM
};

struct OpInfo {
  std::string_view name;
  std::string_view operands;
  std::string_view meaning;
};

inline constexpr OpInfo kOpInfo[] = {
#define ANYGEO_OPCODE_INFO(name, operands, meaning) {#name, operands, meaning},
    ANYGEO_OPCODES(ANYGEO_OPCODE_INFO)
#undef ANYGEO_OPCODE_INFO
};

inline constexpr const OpInfo& info(Op op) { return kOpInfo[static_cast<int>(op)]; }

// A comparison of two registers (LT .. NE) as the same comparison of a register with a constant
// (LTK .. NEK), which the table declares in the same order.
inline constexpr Op compared_with_constant(Op comparison) {
  return static_cast<Op>(static_cast<int>(comparison) - static_cast<int>(Op::LT) + static_cast<int>(Op::LTK));
}
static_assert(compared_with_constant(Op::NE) == Op::NEK && compared_with_constant(Op::GT) == Op::GTK);

// An opcode's fixed operands, and whether a count and that many operands follow, from its format:
// computed once at compile time, since the interpreter steps by it after every instruction.
struct OperandShape {
  std::uint8_t fixed = 0;
  bool variadic = false;
};

inline constexpr OperandShape operand_shape(std::string_view format) {
  OperandShape shape;
  for (char c : format) {
    if (c == '*') {
      shape.variadic = true;
      break;
    }
    ++shape.fixed;
  }
  return shape;
}

inline constexpr OperandShape kOperandShapes[] = {
#define ANYGEO_OPCODE_SHAPE(name, operands, meaning) operand_shape(operands),
    ANYGEO_OPCODES(ANYGEO_OPCODE_SHAPE)
#undef ANYGEO_OPCODE_SHAPE
};

// Words an instruction occupies in the code stream: the opcode, its fixed operands, and for
// variadic ones the count and that many operands.
inline constexpr std::size_t instruction_length(Op op, const std::uint32_t* operands) {
  const OperandShape shape = kOperandShapes[static_cast<int>(op)];
  return 1 + shape.fixed + (shape.variadic ? 1 + operands[shape.fixed] : 0);
}

}  // namespace anygeo
