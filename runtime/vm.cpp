#include "runtime/vm.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "runtime/face_measures.hpp"
#include "runtime/face_path.hpp"

namespace anygeo {
namespace {

// One instruction's view of the machine: a pointer per register (corners point into the input
// batch, the rest into scratch), the constants, the lane count, the next generation.
struct Frame {
  float* const* r;
  const float* k;
  std::size_t n;
  Level* out;
  std::uint32_t rule;
  const FaceBatch& in;
  std::size_t begin;  // of the input faces in `in`
  int generation;
  FaceAttributes attributes;
  std::uint8_t* flags;         // kVectorLanes bytes of scratch
  mutable const Child* child;  // what the next EMIT makes
  const Draws* draws;          // what `random` reads, where not the faces' paths
};

using Operands = const std::uint32_t*;

// The loops below are the whole runtime: each is written so that GCC vectorises it, with the
// float32 operations exactly in the seed's order (the build forbids contraction into FMA).

void exec_LOADK(const Frame& f, Operands o) { std::fill_n(f.r[o[0]], f.n, f.k[o[1]]); }
void exec_MOVE(const Frame& f, Operands o) { std::memcpy(f.r[o[0]], f.r[o[1]], f.n * sizeof(float)); }

void exec_NEG(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict a = f.r[o[1]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = -a[i];
}

void exec_SQRT(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict a = f.r[o[1]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = std::sqrt(a[i]);
}

template <typename Fn>
void binary_rr(const Frame& f, Operands o, Fn fn) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict a = f.r[o[1]];
  const float* __restrict b = f.r[o[2]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = fn(a[i], b[i]);
}
template <typename Fn>
void binary_rk(const Frame& f, Operands o, Fn fn) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict a = f.r[o[1]];
  const float k = f.k[o[2]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = fn(a[i], k);
}
template <typename Fn>
void binary_kr(const Frame& f, Operands o, Fn fn) {
  float* __restrict d = f.r[o[0]];
  const float k = f.k[o[1]];
  const float* __restrict a = f.r[o[2]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = fn(k, a[i]);
}

constexpr auto add = [](float a, float b) { return a + b; };
constexpr auto sub = [](float a, float b) { return a - b; };
constexpr auto mul = [](float a, float b) { return a * b; };
constexpr auto div = [](float a, float b) { return a / b; };

void exec_ADD(const Frame& f, Operands o) { binary_rr(f, o, add); }
void exec_SUB(const Frame& f, Operands o) { binary_rr(f, o, sub); }
void exec_MUL(const Frame& f, Operands o) { binary_rr(f, o, mul); }
void exec_DIV(const Frame& f, Operands o) { binary_rr(f, o, div); }
void exec_ADDK(const Frame& f, Operands o) { binary_rk(f, o, add); }
void exec_SUBK(const Frame& f, Operands o) { binary_rk(f, o, sub); }
void exec_MULK(const Frame& f, Operands o) { binary_rk(f, o, mul); }
void exec_DIVK(const Frame& f, Operands o) { binary_rk(f, o, div); }
void exec_KSUB(const Frame& f, Operands o) { binary_kr(f, o, sub); }
void exec_KDIV(const Frame& f, Operands o) { binary_kr(f, o, div); }

void exec_LENGTH(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict x = f.r[o[1]], * __restrict y = f.r[o[1] + 1], * __restrict z = f.r[o[1] + 2];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
}

void exec_LENGTH_XY(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict x = f.r[o[1]], * __restrict y = f.r[o[1] + 1];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = std::sqrt(x[i] * x[i] + y[i] * y[i]);
}

// Processing's dist(a, b) squares b - a; the square of a - b is the same float.
void exec_DISTANCE(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict ax = f.r[o[1]], * __restrict ay = f.r[o[1] + 1], * __restrict az = f.r[o[1] + 2];
  const float* __restrict bx = f.r[o[2]], * __restrict by = f.r[o[2] + 1], * __restrict bz = f.r[o[2] + 2];
  for (std::size_t i = 0; i < f.n; ++i) {
    const float dx = bx[i] - ax[i], dy = by[i] - ay[i], dz = bz[i] - az[i];
    d[i] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
}

void exec_DISTANCE_XY(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict ax = f.r[o[1]], * __restrict ay = f.r[o[1] + 1];
  const float* __restrict bx = f.r[o[2]], * __restrict by = f.r[o[2] + 1];
  for (std::size_t i = 0; i < f.n; ++i) {
    const float dx = bx[i] - ax[i], dy = by[i] - ay[i];
    d[i] = std::sqrt(dx * dx + dy * dy);
  }
}

void exec_COPY(const Frame& f, Operands o) {
  for (std::uint32_t axis = 0; axis < 3; ++axis) std::memcpy(f.r[o[0] + axis], f.r[o[1] + axis], f.n * sizeof(float));
}

// The seed's `w * A.x + (1 - w) * B.x`, and for z optionally `... + shift` in the same pass.
void lerp(float* __restrict d, const float* __restrict a, const float* __restrict b, float w, std::size_t n) {
  const float v = 1 - w;
  for (std::size_t i = 0; i < n; ++i) d[i] = w * a[i] + v * b[i];
}
void lerp_shift(float* __restrict d, const float* __restrict a, const float* __restrict b, float w,
                const float* __restrict s, std::size_t n) {
  const float v = 1 - w;
  for (std::size_t i = 0; i < n; ++i) d[i] = w * a[i] + v * b[i] + s[i];
}

void exec_EDGEK(const Frame& f, Operands o) {
  for (std::uint32_t axis = 0; axis < 3; ++axis)
    lerp(f.r[o[0] + axis], f.r[o[1] + axis], f.r[o[2] + axis], f.k[o[3]], f.n);
}

void exec_EDGEKS(const Frame& f, Operands o) {
  for (std::uint32_t axis = 0; axis < 2; ++axis)
    lerp(f.r[o[0] + axis], f.r[o[1] + axis], f.r[o[2] + axis], f.k[o[3]], f.n);
  lerp_shift(f.r[o[0] + 2], f.r[o[1] + 2], f.r[o[2] + 2], f.k[o[3]], f.r[o[4]], f.n);
}

void exec_EDGE(const Frame& f, Operands o) {
  const float* __restrict w = f.r[o[3]];
  for (std::uint32_t axis = 0; axis < 3; ++axis) {
    float* __restrict d = f.r[o[0] + axis];
    const float* __restrict a = f.r[o[1] + axis], * __restrict b = f.r[o[2] + axis];
    for (std::size_t i = 0; i < f.n; ++i) d[i] = w[i] * a[i] + (1 - w[i]) * b[i];
  }
}

// (A + B + ...) / count, summed left to right as the seed writes it, then + shift if given.
// The seed's counts (2, 3, 5, 8) get one pass each; larger ones accumulate pass by pass.
template <int Count>
void centroid_fixed(float* __restrict d, const float* const* src, const float* __restrict s, std::size_t n) {
  const float divisor = Count;
  const float* __restrict p[Count];
  for (int j = 0; j < Count; ++j) p[j] = src[j];
  for (std::size_t i = 0; i < n; ++i) {
    float sum = p[0][i];
    for (int j = 1; j < Count; ++j) sum += p[j][i];
    d[i] = s ? sum / divisor + s[i] : sum / divisor;
  }
}

void centroid(float* __restrict d, const float* const* src, std::uint32_t count, const float* __restrict s,
              std::size_t n) {
  switch (count) {
    case 1: return centroid_fixed<1>(d, src, s, n);
    case 2: return centroid_fixed<2>(d, src, s, n);
    case 3: return centroid_fixed<3>(d, src, s, n);
    case 4: return centroid_fixed<4>(d, src, s, n);
    case 5: return centroid_fixed<5>(d, src, s, n);
    case 6: return centroid_fixed<6>(d, src, s, n);
    case 7: return centroid_fixed<7>(d, src, s, n);
    case 8: return centroid_fixed<8>(d, src, s, n);
  }
  const float divisor = static_cast<float>(count);
  for (std::size_t i = 0; i < n; ++i) d[i] = src[0][i] + src[1][i];
  for (std::uint32_t j = 2; j < count; ++j)
    for (std::size_t i = 0; i < n; ++i) d[i] += src[j][i];
  for (std::size_t i = 0; i < n; ++i) d[i] = s ? d[i] / divisor + s[i] : d[i] / divisor;
}

// Operands: destination, [shift], count, nodes.
void centroid_op(const Frame& f, std::uint32_t dst, const float* shift, Operands list) {
  const std::uint32_t count = list[0];
  const float* src[kMaxFaceSize];
  for (std::uint32_t axis = 0; axis < 3; ++axis) {
    for (std::uint32_t j = 0; j < count; ++j) src[j] = f.r[list[1 + j] + axis];
    centroid(f.r[dst + axis], src, count, axis == 2 ? shift : nullptr, f.n);
  }
}

void exec_CENTROID(const Frame& f, Operands o) { centroid_op(f, o[0], nullptr, o + 1); }
void exec_CENTROIDS(const Frame& f, Operands o) { centroid_op(f, o[0], f.r[o[1]], o + 2); }

void exec_SHIFTZ(const Frame& f, Operands o) {
  float* __restrict z = f.r[o[0] + 2];
  const float* __restrict s = f.r[o[1]];
  for (std::size_t i = 0; i < f.n; ++i) z[i] += s[i];
}

void exec_SHIFTZK(const Frame& f, Operands o) {
  float* __restrict z = f.r[o[0] + 2];
  const float s = f.k[o[1]];
  for (std::size_t i = 0; i < f.n; ++i) z[i] += s;
}

template <typename Fn>
void condition(const Frame& f, Operands o, Fn fn) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict a = f.r[o[1]];
  const float* __restrict b = f.r[o[2]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = fn(a[i], b[i]) ? 1.0f : 0.0f;
}

void exec_LT(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a < b; });
}
void exec_LE(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a <= b; });
}
void exec_GT(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a > b; });
}
void exec_GE(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a >= b; });
}
void exec_EQ(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a == b; });
}
void exec_NE(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a != b; });
}
void exec_AND(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a != 0 && b != 0; });
}
void exec_OR(const Frame& f, Operands o) {
  condition(f, o, [](float a, float b) { return a != 0 || b != 0; });
}

void exec_NOT(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const float* __restrict a = f.r[o[1]];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = a[i] == 0 ? 1.0f : 0.0f;
}

void exec_GENERATION(const Frame& f, Operands o) { std::fill_n(f.r[o[0]], f.n, static_cast<float>(f.generation)); }

// The same function --stats measures with, so a guard on `area` sees the bits --stats reports.
void exec_MEASURE(const Frame& f, Operands o) {
  measure_faces(f.in, f.begin, f.n, FaceMeasures{f.r[o[0]], f.r[o[1]], f.r[o[2]], f.flags});
}

void exec_INDEX(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  const std::uint32_t* __restrict index = f.in.index() + f.begin;
  for (std::size_t i = 0; i < f.n; ++i) d[i] = static_cast<float>(index[i]);
}

void exec_RANDOM(const Frame& f, Operands o) {
  float* __restrict d = f.r[o[0]];
  if (f.draws) {
    std::memcpy(d, f.draws->of(o[1]) + f.begin, f.n * sizeof(float));
    return;
  }
  const std::uint64_t* __restrict path = f.in.path() + f.begin;
  for (std::size_t i = 0; i < f.n; ++i) d[i] = uniform(path[i], o[1]);
}

// The attributes a child has beyond its corners, written only where some rule reads them.
void emit_attributes(const Frame& f, FaceBatch& batch, std::size_t at) {
  if (!f.attributes.targets && !f.attributes.materials && !f.attributes.indices && !f.attributes.paths &&
      !f.attributes.generations)
    return;
  const Child& child = *f.child++;
  if (f.attributes.targets) std::fill_n(batch.target() + at, f.n, child.target);
  if (f.attributes.materials) {
    if (child.material == kInheritMaterial)
      std::memcpy(batch.material() + at, f.in.material() + f.begin, f.n * sizeof(std::uint32_t));
    else
      std::fill_n(batch.material() + at, f.n, child.material);
  }
  if (f.attributes.indices) std::fill_n(batch.index() + at, f.n, child.index);
  if (f.attributes.generations)
    std::fill_n(batch.generation_made() + at, f.n, static_cast<std::uint32_t>(f.generation + 1));
  if (f.attributes.paths) {
    std::uint64_t* __restrict to = batch.path() + at;
    const std::uint64_t* __restrict from = f.in.path() + f.begin;
    for (std::size_t i = 0; i < f.n; ++i) to[i] = child_path(from[i], child.index);
  }
}

void exec_EMIT(const Frame& f, Operands o) {
  const std::uint32_t size = o[0];
  FaceBatch& batch = (*f.out)[static_cast<int>(size)];
  const std::size_t at = batch.count();
  for (std::uint32_t c = 0; c < size; ++c)
    for (std::uint32_t axis = 0; axis < 3; ++axis) {
      float* to = batch.plane(static_cast<int>(c * 3 + axis)) + at;
      const float* from = f.r[o[1 + c] + axis];
      if (from != to) std::memcpy(to, from, f.n * sizeof(float));  // equal: the node was built in place
    }
  std::fill_n(batch.rule() + at, f.n, f.rule);
  std::memcpy(batch.root() + at, f.in.root() + f.begin, f.n * sizeof(std::uint32_t));
  emit_attributes(f, batch, at);
  batch.grow(f.n);
}

}  // namespace

const float* Draws::of(std::uint32_t stream) const {
  const auto found = std::find(streams.begin(), streams.end(), stream);
  if (found == streams.end()) throw std::logic_error("a guard draws from a stream it was given no values for");
  return values[static_cast<std::size_t>(found - streams.begin())];
}

Vm::Vm(const Subdivision& subdivision) : flags_(kVectorLanes) {
  std::size_t temporaries = 0, registers = 0;
  for (const RuleProgram& p : subdivision.rules) {
    temporaries = std::max<std::size_t>(temporaries, p.register_count - 3 * p.size);
    registers = std::max<std::size_t>(registers, p.register_count);
  }
  scratch_.reset(new float[std::max<std::size_t>(temporaries, 1) * kVectorLanes]);
  registers_.resize(registers);
}

// Corners are read in place from the input batch; other registers live in scratch, except the
// nodes that are corners of a child (when there is a next generation to build them in).
void Vm::bind(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, Level* out) {
  const int corners = 3 * rule.size;
  for (int r = 0; r < corners; ++r) registers_[r] = const_cast<float*>(in.plane(r)) + begin;
  for (int r = corners; r < rule.register_count; ++r) registers_[r] = scratch_.get() + (r - corners) * kVectorLanes;
  if (!out) return;
  for (const NodeHome& h : rule.homes) {
    FaceBatch& child = (*out)[static_cast<int>(h.size)];
    for (std::uint32_t axis = 0; axis < 3; ++axis)
      registers_[h.reg + axis] = child.plane(static_cast<int>(h.corner * 3 + axis)) + child.count() + h.child * count;
  }
}

void Vm::execute(const RuleProgram& rule, const std::vector<std::uint32_t>& code, const FaceBatch& in,
                 std::size_t begin, std::size_t count, int generation, const FaceAttributes& written, Level* out,
                 const Draws* draws) {
  const Frame frame{registers_.data(), rule.constants.data(), count, out, rule.id, in, begin, generation, written,
                    flags_.data(),     rule.children.data(),  draws};
  const std::uint32_t* pc = code.data();
  const std::uint32_t* end = pc + code.size();
  while (pc < end) {
    const Op op = static_cast<Op>(*pc);
    const std::uint32_t* operands = pc + 1;
    switch (op) {
#define ANYGEO_OPCODE_CASE(name, format, meaning) \
  case Op::name: exec_##name(frame, operands); break;
      ANYGEO_OPCODES(ANYGEO_OPCODE_CASE)
#undef ANYGEO_OPCODE_CASE
    }
    pc += instruction_length(op, operands);
  }
}

void Vm::expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
                const FaceAttributes& written, Level& out) {
  bind(rule, in, begin, count, &out);
  execute(rule, rule.code, in, begin, count, generation, written, &out);
}

void Vm::evaluate_guard(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                        int generation, std::uint8_t* taken, const Draws* draws) {
  bind(rule, in, begin, count, nullptr);
  execute(rule, rule.guard_code, in, begin, count, generation, FaceAttributes{}, nullptr, draws);
  const float* __restrict result = registers_[rule.guard_result];
  for (std::size_t i = 0; i < count; ++i) taken[i] = result[i] != 0;
}

}  // namespace anygeo
