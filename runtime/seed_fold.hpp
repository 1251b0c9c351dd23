// The seed's running minimum and maximum (getMinMaxValues: m = min(m, x) face after face, with
// Processing's min(a, b) = (a < b) ? a : b), kept in a form that parts of a run can compute
// separately and combine in order with the very result the one sequential fold gives.
//
// Folding a sequence X into m is, as a function of m: the identity (X empty); seed_min(m, min X)
// (X has no NaN); or a constant (X has a NaN: the value after it restarts the fold, and a NaN
// last leaves NaN). Such functions compose, so folds of consecutive parts combine exactly.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "api/anygeo.hpp"

namespace anygeo {

inline float seed_min(float a, float b) { return a < b ? a : b; }
inline float seed_max(float a, float b) { return a > b ? a : b; }

// The minima and maxima of n > 0 values of each of M measures of the same faces (v[m][i]), in one
// pass and in parallel lanes, and whether the measure `nan_witness` has a NaN. The lanes start at
// +inf and -inf, which no NaN-free fold can tell from no value at all (seed_min(+inf, x) is x).
template <std::size_t M>
struct Extremes {
  std::array<float, M> min, max;
  bool nan = false;
};

// Running minima and maxima of M measures in 16 parallel lanes, from +inf and -inf (which no
// NaN-free fold can tell from no value at all: seed_min(+inf, x) is x). Not unrolled, a loop over
// the lanes of take() is one vector instruction; unrolled, it stays 16 scalar ones.
template <std::size_t M>
struct LaneExtremes {
  static constexpr std::size_t kLanes = 16;
  float lo[M][kLanes], hi[M][kLanes];
  LaneExtremes() {
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t j = 0; j < kLanes; ++j) {
        lo[m][j] = std::numeric_limits<float>::infinity();
        hi[m][j] = -std::numeric_limits<float>::infinity();
      }
  }
  void take(std::size_t m, std::size_t j, float x) {
    lo[m][j] = seed_min(lo[m][j], x);
    hi[m][j] = seed_max(hi[m][j], x);
  }
  // Across the lanes.
  Extremes<M> reduced() const {
    Extremes<M> e;
    for (std::size_t m = 0; m < M; ++m) {
      e.min[m] = std::numeric_limits<float>::infinity();
      e.max[m] = -std::numeric_limits<float>::infinity();
      for (std::size_t j = 0; j < kLanes; ++j) {
        e.min[m] = seed_min(e.min[m], lo[m][j]);
        e.max[m] = seed_max(e.max[m], hi[m][j]);
      }
    }
    return e;
  }
};

template <std::size_t M>
Extremes<M> extremes(const std::array<const float*, M>& v, std::size_t n, std::size_t nan_witness) {
  constexpr std::size_t kLanes = LaneExtremes<M>::kLanes;
  LaneExtremes<M> lanes;
  std::uint32_t nan[kLanes] = {};
  std::size_t i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    for (std::size_t m = 0; m < M; ++m) {
      const float* x = v[m] + i;
#pragma GCC unroll 1
      for (std::size_t j = 0; j < kLanes; ++j) lanes.take(m, j, x[j]);
    }
    const float* x = v[nan_witness] + i;
#pragma GCC unroll 1
    for (std::size_t j = 0; j < kLanes; ++j) nan[j] |= x[j] != x[j];
  }
  Extremes<M> e = lanes.reduced();
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t k = i; k < n; ++k) {
      e.min[m] = seed_min(e.min[m], v[m][k]);
      e.max[m] = seed_max(e.max[m], v[m][k]);
    }
  for (std::size_t j = 0; j < kLanes; ++j) e.nan |= nan[j] != 0;
  for (std::size_t k = i; k < n; ++k) e.nan |= v[nan_witness][k] != v[nan_witness][k];
  return e;
}

template <bool Max>
class SeedFold;
// Folds n values of each of M measures into a minimum and a maximum of each. `nan_witness` is a
// measure that is NaN wherever another one is (jaggedness, perimeter / area). Where it has no NaN,
// the extremes are taken in parallel lanes (the values are never -0, so equal values are equal
// bits and the order cannot matter); otherwise each measure is folded on its own.
template <std::size_t M>
void add(const std::array<SeedFold<false>*, M>& min, const std::array<SeedFold<true>*, M>& max,
         const std::array<const float*, M>& v, std::size_t n, std::size_t nan_witness);
// Folds the extremes of values with no NaN among them (their order cannot matter).
template <std::size_t M>
void add(const std::array<SeedFold<false>*, M>& min, const std::array<SeedFold<true>*, M>& max, const Extremes<M>& e);
inline void add(SeedFold<false>& min, SeedFold<true>& max, const float* v, std::size_t n) {
  add<1>({&min}, {&max}, {v}, n, 0);
}

template <bool Max>
class SeedFold {
 public:
  // What the fold is as a function of m, exactly: a part of a split run records it in its manifest.
  using Kind = ExtremeFold::Kind;
  SeedFold() = default;
  explicit SeedFold(ExtremeFold fold) : kind_(fold.kind), value_(fold.value) {}
  ExtremeFold state() const { return {kind_, value_}; }
  Kind kind() const { return kind_; }
  float value() const { return value_; }
  // This fold followed by `later`.
  void append(const SeedFold& later) {
    if (later.kind_ == Kind::identity) return;
    if (later.kind_ == Kind::constant) {
      *this = later;
      return;
    }
    then(later.value_);
  }
  float result(float initial) const {
    switch (kind_) {
      case Kind::identity: return initial;
      case Kind::monotone: return pick(initial, value_);
      case Kind::constant: return value_;
    }
    return value_;
  }

 private:
  static float pick(float a, float b) { return Max ? seed_max(a, b) : seed_min(a, b); }
  // The fold of a block with a NaN: a constant, from the values after its last NaN.
  void after_nan(const float* v, std::size_t n) {
    std::size_t last_nan = n - 1;
    while (v[last_nan] == v[last_nan]) --last_nan;
    kind_ = Kind::constant;
    value_ = std::numeric_limits<float>::quiet_NaN();
    if (last_nan + 1 < n) {
      const Extremes<1> after = extremes<1>({v + last_nan + 1}, n - last_nan - 1, 0);
      value_ = Max ? after.max[0] : after.min[0];
    }
  }
  // Composes with seed_min(., x) for a NaN-free x.
  void then(float x) {
    if (kind_ == Kind::identity) {
      kind_ = Kind::monotone;
      value_ = x;
    } else {
      value_ = pick(value_, x);
    }
  }
  Kind kind_ = Kind::identity;
  float value_ = 0;
  template <std::size_t M>
  friend void add(const std::array<SeedFold<false>*, M>&, const std::array<SeedFold<true>*, M>&,
                  const std::array<const float*, M>&, std::size_t, std::size_t);
  template <std::size_t M>
  friend void add(const std::array<SeedFold<false>*, M>&, const std::array<SeedFold<true>*, M>&, const Extremes<M>&);
};

template <std::size_t M>
void add(const std::array<SeedFold<false>*, M>& min, const std::array<SeedFold<true>*, M>& max, const Extremes<M>& e) {
  for (std::size_t m = 0; m < M; ++m) {
    min[m]->then(e.min[m]);
    max[m]->then(e.max[m]);
  }
}

template <std::size_t M>
void add(const std::array<SeedFold<false>*, M>& min, const std::array<SeedFold<true>*, M>& max,
         const std::array<const float*, M>& v, std::size_t n, std::size_t nan_witness) {
  if (n == 0) return;
  const Extremes<M> e = extremes(v, n, nan_witness);
  if (!e.nan) return add(min, max, e);
  for (std::size_t m = 0; m < M; ++m) {
    if (M > 1) {
      add(*min[m], *max[m], v[m], n);
    } else {
      min[m]->after_nan(v[m], n);
      max[m]->after_nan(v[m], n);
    }
  }
}

}  // namespace anygeo
