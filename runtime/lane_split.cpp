#include "runtime/lane_split.hpp"

#include <algorithm>

#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
#include <immintrin.h>
#define ANYGEO_AVX512 1
#endif

namespace anygeo {

#ifndef ANYGEO_AVX512
template <typename T>
static void apply_in_order(T* __restrict to, const T* __restrict from, std::size_t count, std::size_t taken_count,
                           const std::uint32_t* order, const std::uint16_t* taken_mask) {
  T* taken = to;
  T* left = to + taken_count;
  for (std::size_t g = 0, first = 0; first < count; ++g, first += LaneSplit::kGroup) {
    const std::size_t lanes = std::min(LaneSplit::kGroup, count - first);
    const auto n = static_cast<std::size_t>(__builtin_popcount(taken_mask[g]));
    for (std::size_t i = 0; i < n; ++i) *taken++ = from[first + order[first + i]];
    for (std::size_t i = n; i < lanes; ++i) *left++ = from[first + order[first + i]];
  }
}
#else
static __mmask16 first_lanes(unsigned n) { return static_cast<__mmask16>((1u << n) - 1); }
#endif

// Without branches on the results, which chance makes as unpredictable as a coin.
void LaneSplit::plan(const std::uint8_t* holds, std::size_t count) {
  const std::size_t groups = (count + kGroup - 1) / kGroup;
  count_ = count;
  taken_ = 0;
  taken_first_.resize(groups * kGroup);
  left_first_.resize(groups * kGroup);
  taken_before_.resize(groups);
  taken_mask_.resize(groups);
  for (std::size_t g = 0, first = 0; g < groups; ++g, first += kGroup) {
    const auto lanes = static_cast<unsigned>(std::min(kGroup, count - first));
#ifdef ANYGEO_AVX512
    // The lanes past the count are left lanes: their values land behind the left run's last.
    const __m512i lane_numbers = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __mmask16 valid = first_lanes(lanes);
    const __mmask16 mask =
        _mm_mask_cmpneq_epi8_mask(valid, _mm_maskz_loadu_epi8(valid, holds + first), _mm_setzero_si128());
    const auto n = static_cast<unsigned>(__builtin_popcount(mask));
    const __m512i taken = _mm512_maskz_compress_epi32(mask, lane_numbers);
    const __m512i left = _mm512_maskz_compress_epi32(static_cast<__mmask16>(~mask), lane_numbers);
    _mm512_storeu_si512(taken_first_.data() + first,
                        _mm512_mask_expand_epi32(taken, static_cast<__mmask16>(~first_lanes(n)), left));
    _mm512_storeu_si512(left_first_.data() + first,
                        _mm512_mask_expand_epi32(left, static_cast<__mmask16>(~first_lanes(kGroup - n)), taken));
#else
    std::uint32_t* order = taken_first_.data() + first;
    std::uint32_t left[kGroup];
    std::uint16_t mask = 0;
    std::size_t n = 0, m = 0;
    for (std::uint32_t i = 0; i < kGroup; ++i) {
      const std::uint32_t take = i < lanes && holds[first + i] != 0;
      mask = static_cast<std::uint16_t>(mask | take << i);
      order[n] = i;
      left[m] = i;
      n += take;
      m += 1 - take;
    }
    std::copy(left, left + m, order + n);
#endif
    taken_before_[g] = static_cast<std::uint32_t>(taken_);
    taken_mask_[g] = mask;
    taken_ += n;
  }
}

#ifdef ANYGEO_AVX512
// The same instruction as _mm512_permutexvar_epi32, whose undefined pass-through GCC 12 takes for
// an uninitialised value once inlined here.
static __m512i permute(__m512i order, __m512i v) { return _mm512_maskz_permutexvar_epi32(0xFFFF, order, v); }

// Groups g..g+Groups-1 of every plane, plane by plane. Whole: the groups are full and the taken
// run goes on past them, so no store needs a mask.
template <std::size_t Groups, bool Whole>
void LaneSplit::split_groups(const Plane* planes, std::size_t plane_count, std::size_t g) const {
  __m512i by_taken[Groups], by_left[Groups];
  std::size_t from_at[Groups], taken_at[Groups], left_at[Groups];
  for (std::size_t j = 0; j < Groups; ++j) {
    from_at[j] = (g + j) * kGroup;
    by_taken[j] = _mm512_loadu_si512(taken_first_.data() + from_at[j]);
    by_left[j] = _mm512_loadu_si512(left_first_.data() + from_at[j]);
    taken_at[j] = taken_before_[g + j];
    left_at[j] = taken_ + from_at[j] - taken_at[j];
  }
  const __mmask16 valid = Whole ? 0xFFFF : first_lanes(static_cast<unsigned>(std::min(kGroup, count_ - from_at[0])));
  const __mmask16 taken_lanes = Whole ? 0xFFFF : first_lanes(static_cast<unsigned>(__builtin_popcount(taken_mask_[g])));
  for (std::size_t p = 0; p < plane_count; ++p) {
    const Plane plane = planes[p];  // a copy: the stores could, for all the compiler knows, change it
    for (std::size_t j = 0; j < Groups; ++j) {
      const std::uint32_t* from = plane.from + from_at[j];
      const __m512i v = Whole ? _mm512_loadu_si512(from) : _mm512_maskz_loadu_epi32(valid, from);
      if (Whole)
        _mm512_storeu_si512(plane.to + taken_at[j], permute(by_taken[j], v));
      else
        _mm512_mask_storeu_epi32(plane.to + taken_at[j], taken_lanes, permute(by_taken[j], v));
      _mm512_storeu_si512(plane.to + left_at[j], permute(by_left[j], v));
    }
  }
}
#endif

void LaneSplit::apply(const Plane* planes, std::size_t plane_count) const {
#ifdef ANYGEO_AVX512
  const std::size_t groups = (count_ + kGroup - 1) / kGroup;
  const auto whole = [&](std::size_t g) { return (g + 1) * kGroup <= count_ && taken_before_[g] + kGroup <= taken_; };
  std::size_t g = 0;
  // Two groups a plane at a time took 0.6 of the time of one (a plane's 128 bytes read at once).
  for (; g + 2 <= groups && whole(g + 1); g += 2) split_groups<2, true>(planes, plane_count, g);
  for (; g < groups; ++g) {
    if (whole(g))
      split_groups<1, true>(planes, plane_count, g);
    else
      split_groups<1, false>(planes, plane_count, g);
  }
#else
  for (std::size_t p = 0; p < plane_count; ++p)
    apply_in_order(planes[p].to, planes[p].from, count_, taken_, taken_first_.data(), taken_mask_.data());
#endif
}

// Eight 64-bit lanes to a register: each half of a group compressed by its mask.
void LaneSplit::apply(std::uint64_t* __restrict to, const std::uint64_t* __restrict from) const {
#ifdef ANYGEO_AVX512
  std::uint64_t* taken = to;
  std::uint64_t* left = to + taken_;
  for (std::size_t g = 0, first = 0; first < count_; ++g, first += kGroup) {
    const std::size_t lanes = std::min(kGroup, count_ - first);
    for (std::size_t half = 0; half < 2 && half * 8 < lanes; ++half) {
      const unsigned here = static_cast<unsigned>(std::min<std::size_t>(8, lanes - half * 8));
      const auto valid = static_cast<__mmask8>(first_lanes(here));
      const auto take = static_cast<__mmask8>(taken_mask_[g] >> (8 * half)) & valid;
      const auto leave = static_cast<__mmask8>(valid & ~take);
      const __m512i v = _mm512_maskz_loadu_epi64(valid, from + first + 8 * half);
      const unsigned n = static_cast<unsigned>(__builtin_popcount(take));
      const auto first_n = [](unsigned k) { return static_cast<__mmask8>(first_lanes(k)); };
      _mm512_mask_storeu_epi64(taken, first_n(n), _mm512_maskz_compress_epi64(take, v));
      _mm512_mask_storeu_epi64(left, first_n(here - n), _mm512_maskz_compress_epi64(leave, v));
      taken += n;
      left += here - n;
    }
  }
#else
  apply_in_order(to, from, count_, taken_, taken_first_.data(), taken_mask_.data());
#endif
}

}  // namespace anygeo
