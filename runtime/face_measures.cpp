#include "runtime/face_measures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "program/bit_cast.hpp"
#include "runtime/seed_fold.hpp"

namespace anygeo {
namespace {

// The seed's determinant(a, b, c, d, e, f, 1, 1, 1): a*e*i - a*f*h - b*d*i + b*f*g + c*d*h - c*e*g
// with g = h = i = 1 (multiplying by 1 is exact, so the factor is left out).
inline float determinant(float a, float b, float c, float d, float e, float f) {
  return a * e - a * f - b * d + b * f + c * d - c * e;
}

// Corners of the k-th of a face's size - 2 triangles, in the order the seed sums them.
constexpr std::array<int, 3> triangle(int size, int k) {
  if (size == 4) return k == 0 ? std::array{0, 1, 2} : std::array{2, 3, 0};
  if (size == 5) return k == 0 ? std::array{0, 1, 2} : k == 1 ? std::array{2, 4, 0} : std::array{2, 3, 4};
  return {0, k + 1, k + 2};
}

// One loop over the faces, every corner of a face read once: with the size fixed (Size > 0) the
// corner loops unroll and the compiler vectorises across faces; Size 0 takes the size at run time.
// Sums start from their first term, as the seed's do (0 + t would also be t: no term is -0).
inline bool finite(float x) { return std::fabs(x) <= std::numeric_limits<float>::max(); }
// The same on the bits, which vectorises where a comparison of floats into a flag does not: a
// magnitude at or past an infinity's is a NaN or an infinity.
inline std::uint32_t magnitude_bits(float x) { return bit_cast<std::uint32_t>(x) & 0x7FFFFFFF; }
constexpr std::uint32_t kInfinityBits = 0x7F800000;

// Whether any of a face's coordinates is NaN or infinite.
template <int Size>
bool non_finite_face(const float* face, std::ptrdiff_t stride, int corners) {
  bool bad = false;
#pragma GCC unroll 24
  for (int p = 0; p < (Size > 0 ? Size : corners) * 3; ++p) bad |= !finite(face[p * stride]);
  return bad;
}

// Whether any coordinate of faces [0, n) is NaN or infinite: the largest magnitude's bits are
// those of a NaN or an infinity if any is. Sixteen faces at a time, every corner of them: many
// streams of loads at once (plane after plane for a whole slice was slower than the flags it
// spares), each a loop over 16 contiguous lanes, which GCC and Clang both make vector operations
// (Clang left a loop over faces with the corners inside scalar: 40% of a bare run in WebAssembly).
// Faces are flagged one by one only in a slice that has one.
template <int Size>
bool any_non_finite(const float* base, std::ptrdiff_t stride, int corners, std::size_t n) {
  constexpr std::size_t kLanes = 16;
  std::uint32_t largest[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
#pragma GCC unroll 24
    for (int p = 0; p < (Size > 0 ? Size : corners) * 3; ++p) {
      const float* x = base + p * stride + i;
#pragma GCC unroll 1
      for (std::size_t j = 0; j < kLanes; ++j) largest[j] = std::max(largest[j], magnitude_bits(x[j]));
    }
  std::uint32_t all = *std::max_element(largest, largest + kLanes);
  for (; i < n; ++i)
    for (int p = 0; p < (Size > 0 ? Size : corners) * 3; ++p) all = std::max(all, magnitude_bits(base[p * stride + i]));
  return all >= kInfinityBits;
}

struct AreaPerimeter {
  float area, perimeter;
};
// A face's area and perimeter, in the seed's order of operations. Always inlined: the loops that
// call it are vectorised across faces only with its body in them (Clang, for WebAssembly, kept
// it a call for four corners and more once three loops called it).
template <int Size>
[[gnu::always_inline]] inline AreaPerimeter area_perimeter(const float* face, std::ptrdiff_t stride, int corners) {
  auto at = [&](int c, int axis) { return face[(c * 3 + axis) * stride]; };
  float a = 0;
#pragma GCC unroll 8
  for (int k = 0; k + 2 < corners; ++k) {
    const auto [p, q, r] = triangle(corners, k);
    const float dxy = determinant(at(p, 0), at(q, 0), at(r, 0), at(p, 1), at(q, 1), at(r, 1));
    const float dyz = determinant(at(p, 1), at(q, 1), at(r, 1), at(p, 2), at(q, 2), at(r, 2));
    const float dzx = determinant(at(p, 2), at(q, 2), at(r, 2), at(p, 0), at(q, 0), at(r, 0));
    const float t = .5f * std::sqrt(dxy * dxy + dyz * dyz + dzx * dzx);
    a = k == 0 ? t : a + t;
  }
  float length = 0;
#pragma GCC unroll 8
  for (int c = 0; c < corners; ++c) {
    const int d = c + 1 == corners ? 0 : c + 1;
    const float dx = at(d, 0) - at(c, 0), dy = at(d, 1) - at(c, 1), dz = at(d, 2) - at(c, 2);
    const float e = std::sqrt(dx * dx + dy * dy + dz * dz);
    length = c == 0 ? e : length + e;
  }
  return {a, length};
}

// The loop over faces writes floats only: a byte written per face (the non-finite flag) would
// make the compiler take 64 faces a step, four vectors of every plane at once, which spill and are
// read again from memory (twice the time). A non-finite coordinate makes both edges through its
// corner NaN or infinite along its axis, and so the perimeter: the flags are found after the loop,
// from the perimeters, and only faces whose perimeter is not finite (rare: those, and those whose
// measures overflow) are checked coordinate by coordinate.
template <int Size, bool Geometry>
std::size_t measure(const float* __restrict base, std::ptrdiff_t stride, int size, std::size_t n,
                    float* __restrict area, float* __restrict perimeter, float* __restrict jaggedness,
                    std::uint8_t* __restrict non_finite) {
  const int corners = Size > 0 ? Size : size;
  std::size_t count = 0;
  if (!Geometry) {
    if (!any_non_finite<Size>(base, stride, corners, n)) return 0;
    for (std::size_t i = 0; i < n; ++i) {
      non_finite[i] = non_finite_face<Size>(base + i, stride, corners);
      count += non_finite[i];
    }
    return count;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const AreaPerimeter m = area_perimeter<Size>(base + i, stride, corners);
    area[i] = m.area;
    perimeter[i] = m.perimeter;
    jaggedness[i] = m.perimeter / m.area;
  }
  // On the bits, so that the loop is vectorised (a comparison of floats into a flag is not).
  std::uint32_t unsure = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool bad = magnitude_bits(perimeter[i]) >= kInfinityBits;
    non_finite[i] = bad;
    unsure += bad;
  }
  if (unsure)
    for (std::size_t i = 0; i < n; ++i)
      if (non_finite[i]) {
        non_finite[i] = non_finite_face<Size>(base + i, stride, corners);
        count += non_finite[i];
      }
  return count;
}

// The extremes of faces [0, n), folded lane by lane as they are measured, so that no measure is
// stored and read again: sixteen faces a step, each lane loop one vector operation (as in
// extremes()), then the few left. nullopt where a perimeter is not finite or a jaggedness is NaN:
// the faces the seed's fold takes in order.
template <int Size>
std::optional<Extremes<3>> fold_measures(const float* __restrict base, std::ptrdiff_t stride, int size, std::size_t n) {
  constexpr std::size_t kLanes = LaneExtremes<3>::kLanes;
  const int corners = Size > 0 ? Size : size;
  LaneExtremes<3> lanes;
  std::uint32_t unsure[kLanes] = {};
  // Face i + j into lane j (inlined, as area_perimeter is).
  const auto fold = [&](std::size_t i, std::size_t j) __attribute__((always_inline)) {
    const AreaPerimeter m = area_perimeter<Size>(base + i + j, stride, corners);
    const float jaggedness = m.perimeter / m.area;
    lanes.take(0, j, m.area);
    lanes.take(1, j, m.perimeter);
    lanes.take(2, j, jaggedness);
    unsure[j] |= (magnitude_bits(m.perimeter) >= kInfinityBits) | (jaggedness != jaggedness);
  };
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes)
#pragma GCC unroll 1
    for (std::size_t j = 0; j < kLanes; ++j) fold(i, j);
  for (std::size_t j = 0; i + j < n; ++j) fold(i, j);
  for (std::size_t j = 0; j < kLanes; ++j)
    if (unsure[j]) return std::nullopt;
  return lanes.reduced();
}

template <typename Run>
auto by_size(const FaceBatch& batch, Run run) {
  switch (batch.size()) {
    case 3: return run.template operator()<3>();
    case 4: return run.template operator()<4>();
    case 5: return run.template operator()<5>();
    case 6: return run.template operator()<6>();
    case 7: return run.template operator()<7>();
    case 8: return run.template operator()<8>();
    default: return run.template operator()<0>();
  }
}

std::ptrdiff_t stride_of(const FaceBatch& batch) { return batch.size() > 1 ? batch.plane(1) - batch.plane(0) : 0; }

template <bool Geometry>
std::size_t measure_any(const FaceBatch& batch, std::size_t begin, std::size_t n, const FaceMeasures& o) {
  return by_size(batch, [&]<int Size>() {
    return measure<Size, Geometry>(batch.plane(0) + begin, stride_of(batch), batch.size(), n, o.area, o.perimeter,
                                   o.jaggedness, o.non_finite);
  });
}

}  // namespace

std::size_t measure_faces(const FaceBatch& batch, std::size_t begin, std::size_t count, const FaceMeasures& out,
                          bool geometry) {
  return geometry ? measure_any<true>(batch, begin, count, out) : measure_any<false>(batch, begin, count, out);
}

std::optional<Extremes<3>> fold_face_measures(const FaceBatch& batch, std::size_t begin, std::size_t count) {
  return by_size(batch, [&]<int Size>() {
    return fold_measures<Size>(batch.plane(0) + begin, stride_of(batch), batch.size(), count);
  });
}

}  // namespace anygeo
