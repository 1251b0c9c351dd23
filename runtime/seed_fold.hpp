// The seed's running minimum and maximum (getMinMaxValues: m = min(m, x) face after face, with
// Processing's min(a, b) = (a < b) ? a : b), kept in a form that parts of a run can compute
// separately and combine in order with the very result the one sequential fold gives.
//
// Folding a sequence X into m is, as a function of m: the identity (X empty); seed_min(m, min X)
// (X has no NaN); or a constant (X has a NaN: the value after it restarts the fold, and a NaN
// last leaves NaN). Such functions compose, so folds of consecutive parts combine exactly.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

namespace anygeo {

inline float seed_min(float a, float b) { return a < b ? a : b; }
inline float seed_max(float a, float b) { return a > b ? a : b; }

// The extreme of n > 0 NaN-free values, in parallel lanes.
template <bool Max>
float extreme(const float* __restrict v, std::size_t n) {
  constexpr std::size_t kLanes = 16;
  const auto pick = [](float a, float b) { return Max ? seed_max(a, b) : seed_min(a, b); };
  std::size_t i = 0;
  float e = v[0];
  if (n >= kLanes) {
    float lanes[kLanes];
    for (std::size_t j = 0; j < kLanes; ++j) lanes[j] = v[j];
    // Not unrolled, the lane loop is one vector instruction; unrolled, it stays 16 scalar ones.
    for (i = kLanes; i + kLanes <= n; i += kLanes) {
#pragma GCC unroll 1
      for (std::size_t j = 0; j < kLanes; ++j) lanes[j] = pick(lanes[j], v[i + j]);
    }
    e = lanes[0];
    for (std::size_t j = 1; j < kLanes; ++j) e = pick(e, lanes[j]);
  }
  for (; i < n; ++i) e = pick(e, v[i]);
  return e;
}

template <bool Max>
class SeedFold;
// Folds n values into a minimum and a maximum of them. Where the block has no NaN, its extremes
// are taken in parallel lanes (the values are never -0, so equal values are equal bits and the
// order cannot matter).
inline void add(SeedFold<false>& min, SeedFold<true>& max, const float* v, std::size_t n);

template <bool Max>
class SeedFold {
 public:
  // What the fold is as a function of m, exactly: a part of a split run records it in its manifest.
  enum class Kind { identity, monotone, constant };
  SeedFold() = default;
  SeedFold(Kind kind, float value) : kind_(kind), value_(value) {}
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
      value_ = extreme<Max>(v + last_nan + 1, n - last_nan - 1);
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
  friend void add(SeedFold<false>&, SeedFold<true>&, const float*, std::size_t);
};

inline void add(SeedFold<false>& min, SeedFold<true>& max, const float* v, std::size_t n) {
  if (n == 0) return;
  int nans = 0;
  for (std::size_t i = 0; i < n; ++i) nans += v[i] != v[i];
  if (nans == 0) {
    min.then(extreme<false>(v, n));
    max.then(extreme<true>(v, n));
    return;
  }
  min.after_nan(v, n);
  max.after_nan(v, n);
}

}  // namespace anygeo
