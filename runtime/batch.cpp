#include "runtime/batch.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
#include <immintrin.h>
#define ANYGEO_COMPRESS 1
#endif

namespace anygeo {

template <typename T>
static void gather_plane(T* __restrict to, const T* __restrict from, const std::uint32_t* __restrict lanes,
                         std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) to[i] = from[lanes[i]];
}

void FaceBatch::reserve(std::size_t faces) {
  if (faces <= capacity_) return;
  const std::size_t capacity = std::max({faces, capacity_ * 2, kVectorLanes});
  const std::size_t stride = (capacity + kPlanePadding - 1) / kPlanePadding * kPlanePadding + kPlanePadding;
  std::unique_ptr<float[]> data(new float[stride * static_cast<std::size_t>(planes())]);
  std::unique_ptr<std::uint32_t[]> attributes(new std::uint32_t[stride * kAttributes]);
  std::unique_ptr<std::uint64_t[]> paths(new std::uint64_t[stride]);
  if (count_ > 0) {
    for (int p = 0; p < planes(); ++p)
      std::memcpy(data.get() + p * stride, data_.get() + p * stride_, count_ * sizeof(float));
    for (int a = 0; a < kAttributes; ++a)
      std::memcpy(attributes.get() + a * stride, attributes_.get() + a * stride_, count_ * sizeof(std::uint32_t));
    std::memcpy(paths.get(), paths_.get(), count_ * sizeof(std::uint64_t));
  }
  data_ = std::move(data);
  attributes_ = std::move(attributes);
  paths_ = std::move(paths);
  capacity_ = capacity;
  stride_ = stride;
}

void FaceBatch::append(const LooseFace& face) {
  reserve(count_ + 1);
  for (int c = 0; c < size_; ++c)
    for (int axis = 0; axis < 3; ++axis) plane(c * 3 + axis)[count_] = face.corners[c][axis];
  maker()[count_] = face.maker;
  root()[count_] = face.root;
  target()[count_] = face.target;
  material()[count_] = face.material;
  index()[count_] = face.index;
  path()[count_] = face.path;
  ++count_;
}

void FaceBatch::append(const FaceBatch& from, std::size_t begin, std::size_t count) {
  reserve(count_ + count);
  for (int p = 0; p < planes(); ++p) std::memcpy(plane(p) + count_, from.plane(p) + begin, count * sizeof(float));
  for (int a = 0; a < kAttributes; ++a)
    std::memcpy(attribute(Attribute(a)) + count_, from.attribute(Attribute(a)) + begin, count * sizeof(std::uint32_t));
  std::memcpy(path() + count_, from.path() + begin, count * sizeof(std::uint64_t));
  count_ += count;
}

// Every corner plane, the maker and root, and the attribute planes `kept` names, as (this batch's
// plane, `from`'s), for the copies that move faces with only what is kept up to date.
template <typename Fn>
void FaceBatch::each_kept_plane(const FaceBatch& from, const FaceAttributes& kept, Fn fn) {
  for (int p = 0; p < planes(); ++p) fn(plane(p), from.plane(p));
  const auto attribute_plane = [&](Attribute a) { fn(attribute(a), from.attribute(a)); };
  attribute_plane(kMaker);
  attribute_plane(kRoot);
  if (kept.targets) attribute_plane(kTarget);
  if (kept.materials) attribute_plane(kMaterial);
  if (kept.paths) {
    attribute_plane(kIndex);
    fn(path(), from.path());
  }
}

void FaceBatch::gather(const FaceBatch& from, std::size_t begin, const std::uint32_t* lanes, std::size_t count,
                       const FaceAttributes& kept) {
  reserve(count_ + count);
  each_kept_plane(from, kept, [&](auto* to, const auto* source) {
    gather_plane(to + count_, source + begin, lanes, count);
  });
  count_ += count;
}

// Stream compaction of one plane: a scalar loop cannot be vectorised (each lane's destination
// depends on the lanes before it), so where the machine has AVX-512, 16 lanes are compressed at
// once. In a register, then stored under a mask: a compressing store to memory is microcoded on
// AMD's Zen 4 (measured here, slower than gathering by index list).
#ifdef ANYGEO_COMPRESS
static __mmask16 first_lanes(unsigned n) { return static_cast<__mmask16>((1u << n) - 1); }

static void compress_into(std::uint32_t*& to, __mmask16 lanes, __m512i v) {
  const unsigned n = static_cast<unsigned>(__builtin_popcount(lanes));
  _mm512_mask_storeu_epi32(to, first_lanes(n), _mm512_maskz_compress_epi32(lanes, v));
  to += n;
}

static void compress_into(std::uint64_t*& to, __mmask8 lanes, __m512i v) {
  const unsigned n = static_cast<unsigned>(__builtin_popcount(lanes));
  _mm512_mask_storeu_epi64(to, static_cast<__mmask8>(first_lanes(n)), _mm512_maskz_compress_epi64(lanes, v));
  to += n;
}
#endif

template <typename T>
static void partition_plane(T* __restrict taken, T* __restrict rest, const T* __restrict from,
                            const std::uint8_t* __restrict holds, std::size_t count) {
#ifdef ANYGEO_COMPRESS
  static_assert(sizeof(T) == 4 || sizeof(T) == 8);
  using Word = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  auto* to_taken = reinterpret_cast<Word*>(taken);
  auto* to_rest = reinterpret_cast<Word*>(rest);
  for (std::size_t i = 0; i < count; i += 16) {
    const __mmask16 lanes = count - i >= 16 ? __mmask16(0xFFFF) : first_lanes(static_cast<unsigned>(count - i));
    const __mmask16 take = _mm_mask_cmpneq_epi8_mask(lanes, _mm_maskz_loadu_epi8(lanes, holds + i), _mm_setzero_si128());
    const __mmask16 leave = lanes & static_cast<__mmask16>(~take);
    if constexpr (sizeof(T) == 4) {
      const __m512i v = _mm512_maskz_loadu_epi32(lanes, from + i);
      compress_into(to_taken, take, v);
      compress_into(to_rest, leave, v);
    } else {
      for (int half = 0; half < 2; ++half) {
        const auto part = [half](__mmask16 m) { return static_cast<__mmask8>(m >> (8 * half)); };
        const __m512i v = _mm512_maskz_loadu_epi64(part(lanes), from + i + 8 * half);
        compress_into(to_taken, part(take), v);
        compress_into(to_rest, part(leave), v);
      }
    }
  }
#else
  for (std::size_t i = 0; i < count; ++i)
    if (holds[i]) *taken++ = from[i];
    else *rest++ = from[i];
#endif
}

void FaceBatch::partition(const FaceBatch& from, std::size_t begin, std::size_t count, const std::uint8_t* holds,
                          std::size_t taken, const FaceAttributes& kept) {
  reserve(count_ + count);
  each_kept_plane(from, kept, [&](auto* to, const auto* source) {
    partition_plane(to + count_, to + count_ + taken, source + begin, holds, count);
  });
  count_ += count;
}

Level::Level() {
  for (int size = 0; size <= kMaxFaceSize; ++size) batches_[size] = FaceBatch(size);
}

void Level::clear() {
  for (FaceBatch& b : batches_) b.clear();
}

std::size_t Level::face_count() const {
  std::size_t n = 0;
  for (const FaceBatch& b : batches_) n += b.count();
  return n;
}

}  // namespace anygeo
