#include "runtime/vm.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "runtime/face_measures.hpp"
#include "runtime/face_path.hpp"

namespace anygeo {
namespace {

// One instruction's view of the machine: a pointer per register (corners point into the input
// batch, nodes that are child corners into their first child's slot, the rest into scratch), the
// constants, the lane count, the next generation.
struct Frame {
  float* const* r;
  const float* k;
  std::size_t n;  // lanes: child k of a size lands at n * k in its batch
  Level* out;
  std::uint32_t rule;
  const FaceBatch& in;
  std::size_t begin;  // of the input faces in `in`
  int generation;
  FaceAttributes attributes;
  std::uint8_t* flags;                                            // kVectorLanes bytes of scratch
  mutable const Child* child;                                     // what the next EMIT makes
  const Draws* draws;                                             // what `random` reads, where not the faces' paths
  Vm::Homes homes;                                                // where each register is stored
  mutable const Vm::Carried* carried;                             // by the instruction being run
  mutable std::array<std::uint32_t, kMaxFaceSize + 1> emitted{};  // children of each size so far
};

using Operands = const std::uint32_t*;

// The loops below are the whole runtime: each is written so that GCC and Clang vectorise it, with
// the float32 operations exactly in the seed's order (the build forbids contraction into FMA).
// Registers are whole planes that either coincide or do not overlap, so no iteration depends on
// another even where an instruction writes the register it reads (SHIFTZ): GCC's ivdep, Clang's
// assume_safety (which Emscripten's build needs: without it Clang left the loops scalar, their
// many pointers too many to check at run time).
#ifdef __clang__
#define ANYGEO_LANES_INDEPENDENT _Pragma("clang loop vectorize(assume_safety)")
#else
#define ANYGEO_LANES_INDEPENDENT _Pragma("GCC ivdep")
#endif

// The store loops are inlined into each instruction, where the compiler sees the value's lambda and
// vectorises the two together.
// A register with more homes than this has the rest copied from its first after the pass, while
// that is in L1. None of the catalog's has more than T9's centroid, a corner of all six children.
constexpr std::size_t kStoredAtOnce = 6;

// The corners a pass carries (Vm::Carried), resolved to planes for the slice being run.
struct Copies {
  std::size_t count = 0;
  std::array<const float*, Vm::kCarriedAtOnce> from{};
  std::array<float*, Vm::kCarriedAtOnce> to{};
};

Copies carried(const Frame& f, std::uint32_t axis) {
  Copies c;
  c.count = f.carried->count[axis];
  for (std::size_t k = 0; k < c.count; ++k) {
    const Vm::Carried::Copy& copy = f.carried->by_axis[axis][k];
    c.from[k] = f.r[copy.reg];
    c.to[k] = f.homes.planes[copy.home];
  }
  return c;
}

// Copies<Carried> hoisted out of a pass, one lane at a time inside it.
template <std::size_t Carried>
struct CarryLanes {
  static_assert(Carried <= Vm::kCarriedAtOnce);
  [[maybe_unused]] const float *from0, *from1;
  [[maybe_unused]] float *to0, *to1;
  explicit CarryLanes(const Copies& c)
      : from0(c.from[0]),
        from1(c.from[1]),
        to0(Carried > 0 ? c.to[0] : nullptr),
        to1(Carried > 1 ? c.to[1] : nullptr) {}
  [[gnu::always_inline]] void lane(std::size_t i) const {
    if constexpr (Carried > 0) to0[i] = from0[i];
    if constexpr (Carried > 1) to1[i] = from1[i];
  }
};

template <std::size_t Planes, std::size_t Carried, typename Value>
[[gnu::always_inline]] inline void store(float* const* to, std::size_t n, const Copies& copies, Value value) {
  static_assert(Planes >= 1 && Planes <= kStoredAtOnce);
  float* d0 = to[0];
  [[maybe_unused]] float* d1 = Planes > 1 ? to[1] : nullptr;
  [[maybe_unused]] float* d2 = Planes > 2 ? to[2] : nullptr;
  [[maybe_unused]] float* d3 = Planes > 3 ? to[3] : nullptr;
  [[maybe_unused]] float* d4 = Planes > 4 ? to[4] : nullptr;
  [[maybe_unused]] float* d5 = Planes > 5 ? to[5] : nullptr;
  const CarryLanes<Carried> carry(copies);
  ANYGEO_LANES_INDEPENDENT
#pragma GCC unroll 2
  for (std::size_t i = 0; i < n; ++i) {
    const float v = value(i);
    d0[i] = v;
    if constexpr (Planes > 1) d1[i] = v;
    if constexpr (Planes > 2) d2[i] = v;
    if constexpr (Planes > 3) d3[i] = v;
    if constexpr (Planes > 4) d4[i] = v;
    if constexpr (Planes > 5) d5[i] = v;
    carry.lane(i);
  }
}

template <std::size_t Carried, typename Value>
[[gnu::always_inline]] inline void store_homes(const Frame& f, std::span<float* const> to, const Copies& copies,
                                               Value value) {
  switch (std::min(to.size(), kStoredAtOnce)) {
    case 1: return store<1, Carried>(to.data(), f.n, copies, value);
    case 2: return store<2, Carried>(to.data(), f.n, copies, value);
    case 3: return store<3, Carried>(to.data(), f.n, copies, value);
    case 4: return store<4, Carried>(to.data(), f.n, copies, value);
    case 5: return store<5, Carried>(to.data(), f.n, copies, value);
  }
  store<kStoredAtOnce, Carried>(to.data(), f.n, copies, value);
  for (std::size_t k = kStoredAtOnce; k < to.size(); ++k) std::memcpy(to[k], to[0], f.n * sizeof(float));
}

// value(i), lane by lane, into each of `to`; with `copies`, the corners they carry in the same pass.
template <typename Value>
[[gnu::always_inline]] inline void store_all(const Frame& f, std::span<float* const> to, Value value) {
  store_homes<0>(f, to, Copies{}, value);
}

template <typename Value>
[[gnu::always_inline]] inline void store_all(const Frame& f, std::span<float* const> to, const Copies& copies,
                                             Value value) {
  switch (copies.count) {
    case 0: return store_homes<0>(f, to, copies, value);
    case 1: return store_homes<1>(f, to, copies, value);
  }
  store_homes<2>(f, to, copies, value);
}

// Register `reg` = value(i), into its homes, or in place where it has none.
template <typename Value>
[[gnu::always_inline]] inline void produce(const Frame& f, std::uint32_t reg, Value value) {
  const std::span<float* const> homes = f.homes.of(reg);
  if (homes.empty()) return store<1, 0>(f.r + reg, f.n, Copies{}, value);
  store_all(f, homes, value);
}

template <typename Value>
[[gnu::always_inline]] inline void produce(const Frame& f, std::uint32_t reg, const Copies& copies, Value value) {
  const std::span<float* const> homes = f.homes.of(reg);
  store_all(f, homes.empty() ? std::span<float* const>{f.r + reg, 1} : homes, copies, value);
}

// A node's three coordinates in one pass: value(i) gives x, y and z. Its registers have as many
// homes each; a node of one or two homes (most: an edge point of two children) is stored from one
// loop, more from a loop per axis, as the pointers would no longer fit the machine's registers.
using Xyz = std::array<float, 3>;

template <std::size_t Planes, typename Value>
[[gnu::always_inline]] inline void store_xyz(float* const* x, float* const* y, float* const* z, std::size_t n,
                                             Value value) {
  float *x0 = x[0], *y0 = y[0], *z0 = z[0];
  [[maybe_unused]] float *x1 = Planes > 1 ? x[1] : nullptr, *y1 = Planes > 1 ? y[1] : nullptr,
                         *z1 = Planes > 1 ? z[1] : nullptr;
  ANYGEO_LANES_INDEPENDENT
#pragma GCC unroll 2
  for (std::size_t i = 0; i < n; ++i) {
    const Xyz v = value(i);
    x0[i] = v[0];
    y0[i] = v[1];
    z0[i] = v[2];
    if constexpr (Planes > 1) {
      x1[i] = v[0];
      y1[i] = v[1];
      z1[i] = v[2];
    }
  }
}

template <typename Value>
[[gnu::always_inline]] inline void produce_node(const Frame& f, std::uint32_t reg, Value value) {
  const std::span<float*const> x = f.homes.of(reg), y = f.homes.of(reg + 1), z = f.homes.of(reg + 2);
  switch (x.size()) {
    case 0: return store_xyz<1>(f.r + reg, f.r + reg + 1, f.r + reg + 2, f.n, value);
    case 1: return store_xyz<1>(x.data(), y.data(), z.data(), f.n, value);
  }
  store_all(f, x, carried(f, 0), [&value](std::size_t i) { return value(i)[0]; });
  store_all(f, y, carried(f, 1), [&value](std::size_t i) { return value(i)[1]; });
  store_all(f, z, carried(f, 2), [&value](std::size_t i) { return value(i)[2]; });
}

// Two registers computed in one pass, value(i) giving both, each into its homes: one or two
// each (an edge point's), from one loop; more, from one loop each.
template <std::size_t P, std::size_t Q, std::size_t Carried, typename Value>
[[gnu::always_inline]] inline void store_pair(float* const* p, float* const* q, std::size_t n, const Copies& copies,
                                              Value value) {
  float *p0 = p[0], *q0 = q[0];
  [[maybe_unused]] float *p1 = P > 1 ? p[1] : nullptr, *q1 = Q > 1 ? q[1] : nullptr;
  const CarryLanes<Carried> carry(copies);
  ANYGEO_LANES_INDEPENDENT
#pragma GCC unroll 2
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<float, 2> v = value(i);
    p0[i] = v[0];
    if constexpr (P > 1) p1[i] = v[0];
    q0[i] = v[1];
    if constexpr (Q > 1) q1[i] = v[1];
    carry.lane(i);
  }
}

template <std::size_t Carried, typename Value>
[[gnu::always_inline]] inline void store_pair_homes(const Frame& f, std::span<float* const> to_p,
                                                    std::span<float* const> to_q, const Copies& copies, Value value) {
  switch (to_p.size() * 4 + to_q.size()) {
    case 1 * 4 + 1: return store_pair<1, 1, Carried>(to_p.data(), to_q.data(), f.n, copies, value);
    case 1 * 4 + 2: return store_pair<1, 2, Carried>(to_p.data(), to_q.data(), f.n, copies, value);
    case 2 * 4 + 1: return store_pair<2, 1, Carried>(to_p.data(), to_q.data(), f.n, copies, value);
    case 2 * 4 + 2: return store_pair<2, 2, Carried>(to_p.data(), to_q.data(), f.n, copies, value);
  }
  store_all(f, to_p, copies, [&value](std::size_t i) { return value(i)[0]; });
  store_all(f, to_q, [&value](std::size_t i) { return value(i)[1]; });
}

// One axis of two nodes: `copies` are that axis's carried corners.
template <typename Value>
[[gnu::always_inline]] inline void produce_pair(const Frame& f, std::uint32_t p, std::uint32_t q, const Copies& copies,
                                                Value value) {
  std::span<float*const> to_p = f.homes.of(p), to_q = f.homes.of(q);
  if (to_p.empty()) to_p = {f.r + p, 1};
  if (to_q.empty()) to_q = {f.r + q, 1};
  switch (copies.count) {
    case 0: return store_pair_homes<0>(f, to_p, to_q, copies, value);
    case 1: return store_pair_homes<1>(f, to_p, to_q, copies, value);
  }
  store_pair_homes<2>(f, to_p, to_q, copies, value);
}

// The parent's corners that no instruction carries into the children's slots that are theirs.
void copy_corners(const Frame& f, std::span<const std::uint32_t> corners) {
  for (std::uint32_t reg : corners) {
    const float *x = f.r[reg], *y = f.r[reg + 1], *z = f.r[reg + 2];
    produce_node(f, reg, [=](std::size_t i) { return Xyz{x[i], y[i], z[i]}; });
  }
}

void exec_LOADK(const Frame& f, Operands o) {
  const float k = f.k[o[1]];
  produce(f, o[0], [k](std::size_t) { return k; });
}

void exec_MOVE(const Frame& f, Operands o) {
  const float* a = f.r[o[1]];
  produce(f, o[0], [a](std::size_t i) { return a[i]; });
}

void exec_NEG(const Frame& f, Operands o) {
  const float* a = f.r[o[1]];
  produce(f, o[0], [a](std::size_t i) { return -a[i]; });
}

void exec_SQRT(const Frame& f, Operands o) {
  const float* a = f.r[o[1]];
  produce(f, o[0], [a](std::size_t i) { return std::sqrt(a[i]); });
}

template <typename Fn>
void binary_rr(const Frame& f, Operands o, Fn fn) {
  const float *a = f.r[o[1]], *b = f.r[o[2]];
  produce(f, o[0], [a, b, fn](std::size_t i) { return fn(a[i], b[i]); });
}
template <typename Fn>
void binary_rk(const Frame& f, Operands o, Fn fn) {
  const float* a = f.r[o[1]];
  const float k = f.k[o[2]];
  produce(f, o[0], [a, k, fn](std::size_t i) { return fn(a[i], k); });
}
template <typename Fn>
void binary_kr(const Frame& f, Operands o, Fn fn) {
  const float k = f.k[o[1]];
  const float* a = f.r[o[2]];
  produce(f, o[0], [a, k, fn](std::size_t i) { return fn(k, a[i]); });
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
  const float *x = f.r[o[1]], *y = f.r[o[1] + 1], *z = f.r[o[1] + 2];
  produce(f, o[0], [x, y, z](std::size_t i) { return std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]); });
}

void exec_LENGTH_XY(const Frame& f, Operands o) {
  const float *x = f.r[o[1]], *y = f.r[o[1] + 1];
  produce(f, o[0], [x, y](std::size_t i) { return std::sqrt(x[i] * x[i] + y[i] * y[i]); });
}

void exec_LENGTH_XY_DIVK(const Frame& f, Operands o) {
  const float *x = f.r[o[1]], *y = f.r[o[1] + 1];
  const float k = f.k[o[2]];
  produce(f, o[0], [x, y, k](std::size_t i) { return std::sqrt(x[i] * x[i] + y[i] * y[i]) / k; });
}

// Processing's dist(a, b) squares b - a; the square of a - b is the same float.
void exec_DISTANCE(const Frame& f, Operands o) {
  const float *ax = f.r[o[1]], *ay = f.r[o[1] + 1], *az = f.r[o[1] + 2];
  const float *bx = f.r[o[2]], *by = f.r[o[2] + 1], *bz = f.r[o[2] + 2];
  produce(f, o[0], [=](std::size_t i) {
    const float dx = bx[i] - ax[i], dy = by[i] - ay[i], dz = bz[i] - az[i];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  });
}

void exec_DISTANCE_XY(const Frame& f, Operands o) {
  const float *ax = f.r[o[1]], *ay = f.r[o[1] + 1];
  const float *bx = f.r[o[2]], *by = f.r[o[2] + 1];
  produce(f, o[0], [=](std::size_t i) {
    const float dx = bx[i] - ax[i], dy = by[i] - ay[i];
    return std::sqrt(dx * dx + dy * dy);
  });
}

void exec_COPY(const Frame& f, Operands o) {
  const float *x = f.r[o[1]], *y = f.r[o[1] + 1], *z = f.r[o[1] + 2];
  produce_node(f, o[0], [=](std::size_t i) { return Xyz{x[i], y[i], z[i]}; });
}

// The seed's `w * A.x + (1 - w) * B.x`, and for z optionally `... + shift` in the same pass.
void exec_EDGEK(const Frame& f, Operands o) {
  const float *ax = f.r[o[1]], *ay = f.r[o[1] + 1], *az = f.r[o[1] + 2];
  const float *bx = f.r[o[2]], *by = f.r[o[2] + 1], *bz = f.r[o[2] + 2];
  const float w = f.k[o[3]], v = 1 - w;
  produce_node(f, o[0], [=](std::size_t i) {
    return Xyz{w * ax[i] + v * bx[i], w * ay[i] + v * by[i], w * az[i] + v * bz[i]};
  });
}

void exec_EDGEKS(const Frame& f, Operands o) {
  const float *ax = f.r[o[1]], *ay = f.r[o[1] + 1], *az = f.r[o[1] + 2];
  const float *bx = f.r[o[2]], *by = f.r[o[2] + 1], *bz = f.r[o[2] + 2];
  const float w = f.k[o[3]], v = 1 - w;
  const float* s = f.r[o[4]];
  produce_node(f, o[0], [=](std::size_t i) {
    return Xyz{w * ax[i] + v * bx[i], w * ay[i] + v * by[i], w * az[i] + v * bz[i] + s[i]};
  });
}

void exec_EDGEKS2(const Frame& f, Operands o) {
  const float wn = f.k[o[4]], vn = 1 - wn, wm = f.k[o[5]], vm = 1 - wm;
  const float* s = f.r[o[6]];
  for (std::uint32_t axis = 0; axis < 2; ++axis) {
    const float *a = f.r[o[2] + axis], *b = f.r[o[3] + axis];
    produce_pair(f, o[0] + axis, o[1] + axis, carried(f, axis), [=](std::size_t i) {
      return std::array<float, 2>{wn * a[i] + vn * b[i], wm * a[i] + vm * b[i]};
    });
  }
  const float *a = f.r[o[2] + 2], *b = f.r[o[3] + 2];
  produce_pair(f, o[0] + 2, o[1] + 2, carried(f, 2), [=](std::size_t i) {
    return std::array<float, 2>{wn * a[i] + vn * b[i] + s[i], wm * a[i] + vm * b[i] + s[i]};
  });
}

void exec_EDGE(const Frame& f, Operands o) {
  const float *ax = f.r[o[1]], *ay = f.r[o[1] + 1], *az = f.r[o[1] + 2];
  const float *bx = f.r[o[2]], *by = f.r[o[2] + 1], *bz = f.r[o[2] + 2];
  const float* w = f.r[o[3]];
  produce_node(f, o[0], [=](std::size_t i) {
    const float v = 1 - w[i];
    return Xyz{w[i] * ax[i] + v * bx[i], w[i] * ay[i] + v * by[i], w[i] * az[i] + v * bz[i]};
  });
}

// (A + B + ...) / count, summed left to right as the seed writes it, then + shift if given.
// Counts up to 8 (the seed's are 2, 3, 5 and 8) get one pass each, per axis; larger ones
// accumulate pass by pass into the register, which the last pass divides.
template <int Count>
void centroid_fixed(const Frame& f, std::uint32_t dst, const float* const* src, const float* s, const Copies& copies) {
  const float divisor = Count;
  std::array<const float*, Count> p;
  std::copy_n(src, Count, p.begin());
  const auto sum = [p](std::size_t i) {
    float total = p[0][i];
    for (int j = 1; j < Count; ++j) total += p[j][i];
    return total;
  };
  if (s)
    produce(f, dst, copies, [=](std::size_t i) { return sum(i) / divisor + s[i]; });
  else
    produce(f, dst, copies, [=](std::size_t i) { return sum(i) / divisor; });
}

void centroid(const Frame& f, std::uint32_t dst, const float* const* src, std::uint32_t count, const float* s,
              const Copies& copies) {
  switch (count) {
    case 1: return centroid_fixed<1>(f, dst, src, s, copies);
    case 2: return centroid_fixed<2>(f, dst, src, s, copies);
    case 3: return centroid_fixed<3>(f, dst, src, s, copies);
    case 4: return centroid_fixed<4>(f, dst, src, s, copies);
    case 5: return centroid_fixed<5>(f, dst, src, s, copies);
    case 6: return centroid_fixed<6>(f, dst, src, s, copies);
    case 7: return centroid_fixed<7>(f, dst, src, s, copies);
    case 8: return centroid_fixed<8>(f, dst, src, s, copies);
  }
  const float divisor = static_cast<float>(count);
  float* d = f.r[dst];
  for (std::size_t i = 0; i < f.n; ++i) d[i] = src[0][i] + src[1][i];
  for (std::uint32_t j = 2; j < count; ++j)
    for (std::size_t i = 0; i < f.n; ++i) d[i] += src[j][i];
  if (s)
    produce(f, dst, copies, [=](std::size_t i) { return d[i] / divisor + s[i]; });
  else
    produce(f, dst, copies, [=](std::size_t i) { return d[i] / divisor; });
}

// Operands: destination, [shift], count, nodes.
void centroid_op(const Frame& f, std::uint32_t dst, const float* shift, Operands list) {
  const std::uint32_t count = list[0];
  const float* src[kMaxFaceSize];
  for (std::uint32_t axis = 0; axis < 3; ++axis) {
    for (std::uint32_t j = 0; j < count; ++j) src[j] = f.r[list[1 + j] + axis];
    centroid(f, dst + axis, src, count, axis == 2 ? shift : nullptr, carried(f, axis));
  }
}

void exec_CENTROID(const Frame& f, Operands o) { centroid_op(f, o[0], nullptr, o + 1); }
void exec_CENTROIDS(const Frame& f, Operands o) { centroid_op(f, o[0], f.r[o[1]], o + 2); }

void exec_SHIFTZ(const Frame& f, Operands o) {
  const float *z = f.r[o[0] + 2], *s = f.r[o[1]];
  produce(f, o[0] + 2, [z, s](std::size_t i) { return z[i] + s[i]; });
}

void exec_SHIFTZK(const Frame& f, Operands o) {
  const float* z = f.r[o[0] + 2];
  const float s = f.k[o[1]];
  produce(f, o[0] + 2, [z, s](std::size_t i) { return z[i] + s; });
}

// A comparison or connective as the 1 or 0 its register holds, for binary_rr and binary_rk.
template <typename Fn>
constexpr auto condition(Fn holds) {
  return [holds](float a, float b) { return holds(a, b) ? 1.0f : 0.0f; };
}

constexpr auto less = condition([](float a, float b) { return a < b; });
constexpr auto less_equal = condition([](float a, float b) { return a <= b; });
constexpr auto greater = condition([](float a, float b) { return a > b; });
constexpr auto greater_equal = condition([](float a, float b) { return a >= b; });
constexpr auto equal = condition([](float a, float b) { return a == b; });
constexpr auto not_equal = condition([](float a, float b) { return a != b; });

void exec_LT(const Frame& f, Operands o) { binary_rr(f, o, less); }
void exec_LE(const Frame& f, Operands o) { binary_rr(f, o, less_equal); }
void exec_GT(const Frame& f, Operands o) { binary_rr(f, o, greater); }
void exec_GE(const Frame& f, Operands o) { binary_rr(f, o, greater_equal); }
void exec_EQ(const Frame& f, Operands o) { binary_rr(f, o, equal); }
void exec_NE(const Frame& f, Operands o) { binary_rr(f, o, not_equal); }
void exec_LTK(const Frame& f, Operands o) { binary_rk(f, o, less); }
void exec_LEK(const Frame& f, Operands o) { binary_rk(f, o, less_equal); }
void exec_GTK(const Frame& f, Operands o) { binary_rk(f, o, greater); }
void exec_GEK(const Frame& f, Operands o) { binary_rk(f, o, greater_equal); }
void exec_EQK(const Frame& f, Operands o) { binary_rk(f, o, equal); }
void exec_NEK(const Frame& f, Operands o) { binary_rk(f, o, not_equal); }
void exec_AND(const Frame& f, Operands o) {
  binary_rr(f, o, condition([](float a, float b) { return a != 0 && b != 0; }));
}
void exec_OR(const Frame& f, Operands o) {
  binary_rr(f, o, condition([](float a, float b) { return a != 0 || b != 0; }));
}

void exec_NOT(const Frame& f, Operands o) {
  const float* a = f.r[o[1]];
  produce(f, o[0], [a](std::size_t i) { return a[i] == 0 ? 1.0f : 0.0f; });
}

void exec_GENERATION(const Frame& f, Operands o) {
  const auto generation = static_cast<float>(f.generation);
  produce(f, o[0], [generation](std::size_t) { return generation; });
}

// The same function --stats measures with, so a guard on `area` sees the bits --stats reports.
void exec_MEASURE(const Frame& f, Operands o) {
  measure_faces(f.in, f.begin, f.n, FaceMeasures{f.r[o[0]], f.r[o[1]], f.r[o[2]], f.flags});
  for (std::uint32_t k = 0; k < 3; ++k) {  // never a child's corner, as it is: kept general
    const float* measured = f.r[o[k]];
    for (float* home : f.homes.of(o[k]))
      if (home != measured) std::memcpy(home, measured, f.n * sizeof(float));
  }
}

void exec_INDEX(const Frame& f, Operands o) {
  const std::uint32_t* index = f.in.index() + f.begin;
  produce(f, o[0], [index](std::size_t i) { return static_cast<float>(index[i]); });
}

void exec_RANDOM(const Frame& f, Operands o) {
  if (f.draws) {
    const float* drawn = f.draws->of(o[1]) + f.begin;
    return produce(f, o[0], [drawn](std::size_t i) { return drawn[i]; });
  }
  const std::uint64_t* path = f.in.path() + f.begin;
  const std::uint32_t stream = o[1];
  produce(f, o[0], [path, stream](std::size_t i) { return uniform(path[i], stream); });
}

// Of the attributes a child may have beyond its corners, those EMIT writes; its rule, root and
// generation of making are the batch's to give (FaceBatch::grow_children).
bool any(const FaceAttributes& a) { return a.targets || a.materials || a.indices || a.paths; }

// The attributes a child has beyond its corners, written only where some rule reads them: `at`
// is where the first lane's child goes.
void emit_attributes(const Frame& f, FaceBatch& batch, std::size_t at) {
  if (!any(f.attributes)) return;
  const Child& child = *f.child++;
  const std::size_t n = f.n, from = f.begin;
  if (f.attributes.targets) std::fill_n(batch.target() + at, n, child.target);
  if (f.attributes.materials) {
    if (child.material == kInheritMaterial)
      std::memcpy(batch.material() + at, f.in.material() + from, n * sizeof(std::uint32_t));
    else
      std::fill_n(batch.material() + at, n, child.material);
  }
  if (f.attributes.indices) std::fill_n(batch.index() + at, n, child.index);
  if (f.attributes.paths) {
    std::uint64_t* __restrict to = batch.path() + at;
    const std::uint64_t* __restrict parent = f.in.path() + from;
    for (std::size_t i = 0; i < n; ++i) to[i] = child_path(parent[i], child.index);
  }
}

// The child's corners are in its slots already (their homes), and Vm::expand gives every child
// its rule, root and generation of making: EMIT writes the attributes only some rules read. Where none is written, the
// EMITs that end a rule's code are not run at all (Layout::before_emits).
void exec_EMIT(const Frame& f, Operands o) {
  const std::uint32_t size = o[0];
  FaceBatch& batch = (*f.out)[static_cast<int>(size)];
  emit_attributes(f, batch, batch.count() + f.emitted[size]++ * f.n);
}

// The nodes an instruction reads in passes of one axis each, where it can carry their homes: not
// where it makes one pass of all three axes (an edge point with one home or none).
std::vector<std::uint32_t> read_axis_by_axis(Op op, Operands o, const std::vector<std::uint32_t>& first) {
  const auto nodes = [](Operands list) { return std::vector<std::uint32_t>(list + 1, list + 1 + list[0]); };
  switch (op) {
    case Op::EDGEKS2: return {o[2], o[3]};
    case Op::EDGE:
    case Op::EDGEK:
    case Op::EDGEKS:
      if (first[o[0] + 1] - first[o[0]] < 2) return {};
      return {o[1], o[2]};
    case Op::CENTROID: return nodes(o + 1);
    case Op::CENTROIDS: return nodes(o + 2);
    default: return {};
  }
}

const Vm::Carried kNothingCarried{};

}  // namespace

const float* Draws::of(std::uint32_t stream) const {
  const auto found = std::find(streams.begin(), streams.end(), stream);
  if (found == streams.end()) throw std::logic_error("a guard draws from a stream it was given no values for");
  return values[static_cast<std::size_t>(found - streams.begin())];
}

Vm::Vm(const Subdivision& subdivision) : flags_(kVectorLanes) {
  std::size_t temporaries = 0, homes = 0, registers = 0;
  for (const RuleProgram& p : subdivision.rules) {
    temporaries = std::max<std::size_t>(temporaries, p.register_count - 3 * p.size);
    homes = std::max(homes, p.homes.size());
    registers = std::max<std::size_t>(registers, p.register_count);
  }
  no_homes_.assign(registers + 1, 0);
  scratch_.reset(new float[std::max<std::size_t>(temporaries, 1) * kVectorLanes]);
  planes_.resize(3 * homes);
  layouts_.resize(subdivision.rules.size());
  for (const RuleProgram& rule : subdivision.rules) {
    Layout& layout = layouts_[rule.id];
    const auto corners = static_cast<std::uint32_t>(3 * rule.size);
    layout.registers.resize(static_cast<std::size_t>(rule.register_count));
    for (std::size_t r = corners; r < layout.registers.size(); ++r) layout.registers[r] = scratch(r, corners);
    // A node's homes side by side in planes_, per axis: x's, then y's, then z's.
    std::vector<std::uint32_t> homes_of(layout.registers.size()), placed(layout.registers.size());
    for (const NodeHome& h : rule.homes)
      for (std::uint32_t axis = 0; axis < 3; ++axis) ++homes_of[h.reg + axis];
    layout.first.assign(layout.registers.size() + 1, 0);
    for (std::size_t r = 0; r < layout.registers.size(); ++r) layout.first[r + 1] = layout.first[r] + homes_of[r];
    for (const NodeHome& h : rule.homes) {
      const std::uint32_t x = layout.first[h.reg] + placed[h.reg]++, spacing = homes_of[h.reg];
      layout.homes.push_back({x, x + spacing, x + 2 * spacing, h.size, h.child, 3 * h.corner});
      if (h.reg >= corners && placed[h.reg] == 1) layout.homed.push_back(h.reg);
    }
    for (std::uint32_t reg : layout.homed)
      for (std::uint32_t axis = 0; axis < 3; ++axis)
        layout.homed_planes.emplace_back(reg + axis, layout.first[reg + axis]);
    // Bound a size at a time, that size's batch looked up once.
    std::stable_sort(layout.homes.begin(), layout.homes.end(),
                     [](const Home& a, const Home& b) { return a.size < b.size; });
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (rule.children_by_size[size]) {
        layout.children.emplace_back(size, rule.children_by_size[size]);
        layout.homes_end.push_back(static_cast<std::size_t>(
            std::upper_bound(layout.homes.begin(), layout.homes.end(), static_cast<std::uint32_t>(size),
                             [](std::uint32_t s, const Home& h) { return s < h.size; }) -
            layout.homes.begin()));
      }
    plan_carrying(rule, layout);
    layout.before_emits = rule.code.size();
    for (std::size_t at = 0; at < rule.code.size();) {
      const auto op = static_cast<Op>(rule.code[at]);
      const std::size_t next = at + instruction_length(op, rule.code.data() + at + 1);
      if (op != Op::EMIT) layout.before_emits = next;
      at = next;
    }
  }
}

// Each corner with homes goes with the first instruction that reads it axis by axis and has room in
// its passes for all its homes; the rest are copied before the first instruction.
void Vm::plan_carrying(const RuleProgram& rule, Layout& layout) {
  const auto corners = static_cast<std::uint32_t>(3 * rule.size);
  std::vector<bool> placed(rule.size);
  for (std::size_t at = 0; at < rule.code.size();) {
    const auto op = static_cast<Op>(rule.code[at]);
    const std::uint32_t* operands = rule.code.data() + at + 1;
    Carried& carried = layout.carried.emplace_back();
    for (std::uint32_t node : read_axis_by_axis(op, operands, layout.first)) {
      const std::uint32_t homes = layout.first[node + 1] - layout.first[node];
      if (node >= corners || homes == 0 || placed[node / 3] || carried.count[0] + homes > kCarriedAtOnce) continue;
      placed[node / 3] = true;
      for (std::uint32_t axis = 0; axis < 3; ++axis)
        for (std::uint32_t home = 0; home < homes; ++home)
          carried.by_axis[axis][carried.count[axis]++] = {node + axis, layout.first[node + axis] + home};
    }
    at += instruction_length(op, operands);
  }
  for (std::uint32_t reg = 0; reg < corners; reg += 3)
    if (!placed[reg / 3] && layout.first[reg + 1] > layout.first[reg]) layout.copied.push_back(reg);
}

float* Vm::scratch(std::size_t reg, std::size_t corners) const {
  return scratch_.get() + (reg - corners) * kVectorLanes;
}

// Corners are read in place from the input batch; other registers live in scratch, except the
// nodes that are corners of children (when there is a next generation to build them in), which
// live in their first child's slot.
void Vm::bind(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, Level* out) {
  Layout& layout = layouts_[rule.id];
  const auto corners = static_cast<std::uint32_t>(3 * rule.size);
  for (std::uint32_t r = 0; r < corners; ++r) layout.registers[r] = const_cast<float*>(in.plane(r)) + begin;
  if (!out) {  // homed nodes back in scratch, should a guard read one
    for (std::uint32_t reg : layout.homed)
      for (std::uint32_t axis = 0; axis < 3; ++axis) layout.registers[reg + axis] = scratch(reg + axis, corners);
    return;
  }
  const Home* home = layout.homes.data();
  for (std::size_t k = 0; k < layout.children.size(); ++k) {
    FaceBatch& batch = (*out)[layout.children[k].first];
    float* const lanes = batch.plane(0) + batch.count();
    const std::size_t stride = batch.plane_stride();
    for (const Home* end = layout.homes.data() + layout.homes_end[k]; home < end; ++home) {
      float* const x = lanes + home->plane * stride + home->child * count;
      planes_[home->x] = x;
      planes_[home->y] = x + stride;
      planes_[home->z] = x + 2 * stride;
    }
  }
  for (const auto& [reg, plane] : layout.homed_planes) layout.registers[reg] = planes_[plane];
}

void Vm::execute(const RuleProgram& rule, std::span<const std::uint32_t> code, const FaceBatch& in, std::size_t begin,
                 std::size_t count, int generation, const FaceAttributes& written, Level* out, const Draws* draws) {
  const Layout& layout = layouts_[rule.id];
  // A guard's registers are never homed: it stores nothing into children.
  const Homes homes{out ? layout.first.data() : no_homes_.data(), planes_.data()};
  const Frame frame{
      layout.registers.data(), rule.constants.data(), count, out,   rule.id,         in, begin, generation, written,
      flags_.data(),           rule.children.data(),  draws, homes, &kNothingCarried};
  const Carried* carried = nullptr;  // a guard's code stores nothing into children, so carries nothing
  if (out) {
    copy_corners(frame, layout.copied);
    carried = layout.carried.data();
  }
  const std::uint32_t* pc = code.data();
  const std::uint32_t* const end = pc + code.size();
  while (pc < end) {
    if (carried) frame.carried = carried++;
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
  const std::span<const std::uint32_t> code(rule.code);
  execute(rule, any(written) ? code : code.first(layouts_[rule.id].before_emits), in, begin, count, generation, written,
          &out);
  const std::uint32_t* roots = written.origins ? in.root() + begin : nullptr;
  for (const auto& [size, children] : layouts_[rule.id].children)
    out[size].grow_children(children, count, rule.id, roots, static_cast<std::uint32_t>(generation + 1));
}

std::size_t Vm::evaluate_guard(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                               int generation, std::uint8_t* taken, const Draws* draws) {
  bind(rule, in, begin, count, nullptr);
  execute(rule, rule.guard_code, in, begin, count, generation, FaceAttributes{}, nullptr, draws);
  const float* __restrict result = layouts_[rule.id].registers[rule.guard_result];
  std::uint8_t* __restrict holds = taken;
  std::size_t held = 0;
  for (std::size_t i = 0; i < count; ++i) {
    holds[i] = result[i] != 0;
    held += holds[i];
  }
  return held;
}

}  // namespace anygeo
