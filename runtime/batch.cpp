#include "runtime/batch.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <type_traits>
#include <utility>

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
  AlignedArray<float> data = allocate_aligned<float>(stride * static_cast<std::size_t>(planes()));
  AlignedArray<std::uint32_t> attributes = allocate_aligned<std::uint32_t>(stride * kAttributes);
  AlignedArray<std::uint64_t> paths = allocate_aligned<std::uint64_t>(stride);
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

void FaceBatch::spell_out(Attribute a) {
  if (same_[a]) std::fill_n(attribute(a), count_, *std::exchange(same_[a], std::nullopt));
}

void FaceBatch::give(Attribute a, std::uint32_t v, std::size_t count) {
  if (count_ == 0 || same_[a] == v) {
    same_[a] = v;
    return;
  }
  spell_out(a);
  std::fill_n(attribute(a) + count_, count, v);
}

void FaceBatch::take_recorded(const FaceBatch& from, std::size_t count) {
  for (Attribute a : kRecordable)
    if (from.same_[a])
      give(a, *from.same_[a], count);
    else
      spell_out(a);
}

void FaceBatch::grow_children(std::size_t children, std::size_t parents, std::uint32_t rule, const std::uint32_t* roots,
                              std::uint32_t made_in) {
  const std::size_t count = children * parents;
  if (roots) {  // read from the plane by the sinks that read roots
    spell_out(kRule);
    std::fill_n(this->rule() + count_, count, rule);
    for (std::size_t k = 0; k < children; ++k)
      std::memcpy(root() + count_ + k * parents, roots, parents * sizeof(std::uint32_t));
  } else {
    give(kRule, rule, count);
  }
  if (keeps_generations_) give(kGenerationMade, made_in, count);
  count_ += count;
}

void FaceBatch::append(const LooseFace& face) {
  for (Attribute a : kRecordable) spell_out(a);
  reserve(count_ + 1);
  for (int c = 0; c < size_; ++c)
    for (int axis = 0; axis < 3; ++axis) plane(c * 3 + axis)[count_] = face.corners[c][axis];
  rule()[count_] = face.rule;
  root()[count_] = face.root;
  target()[count_] = face.target;
  material()[count_] = face.material;
  index()[count_] = face.index;
  path()[count_] = face.path;
  generation_made()[count_] = face.generation_made;
  ++count_;
}

void FaceBatch::append(const FaceBatch& from, std::size_t begin, std::size_t count) {
  reserve(count_ + count);
  take_recorded(from, count);
  for (int p = 0; p < planes(); ++p) std::memcpy(plane(p) + count_, from.plane(p) + begin, count * sizeof(float));
  for (int a = 0; a < kAttributes; ++a)
    if (!from.same_[a])
      std::memcpy(attribute(Attribute(a)) + count_, from.attribute(Attribute(a)) + begin,
                  count * sizeof(std::uint32_t));
  std::memcpy(path() + count_, from.path() + begin, count * sizeof(std::uint64_t));
  count_ += count;
}

// Every corner plane and the attribute planes `kept` names (FaceAttributes::origins: the rule and
// root), as (this batch's plane, `from`'s), for the copies that move faces with only what is read
// of them; not the attributes `from` records once (take_recorded).
template <typename Fn>
void FaceBatch::each_kept_plane(const FaceBatch& from, const FaceAttributes& kept, Fn fn) {
  for (int p = 0; p < planes(); ++p) fn(plane(p), from.plane(p));
  const auto attribute_plane = [&](Attribute a) {
    if (!from.same_[a]) fn(attribute(a), from.attribute(a));
  };
  if (kept.origins) {
    attribute_plane(kRule);
    attribute_plane(kRoot);
  }
  if (kept.targets) attribute_plane(kTarget);
  if (kept.materials) attribute_plane(kMaterial);
  if (kept.indices) attribute_plane(kIndex);
  if (kept.generations) attribute_plane(kGenerationMade);
  if (kept.paths) fn(path(), from.path());
}

void FaceBatch::gather(const FaceBatch& from, std::size_t begin, const std::uint32_t* lanes, std::size_t count,
                       const FaceAttributes& kept) {
  reserve(count_ + count);
  take_recorded(from, count);
  each_kept_plane(from, kept,
                  [&](auto* to, const auto* source) { gather_plane(to + count_, source + begin, lanes, count); });
  count_ += count;
}

void FaceBatch::partition(const FaceBatch& from, std::size_t begin, const LaneSplit& split,
                          const FaceAttributes& kept) {
  reserve(count_ + split.count());
  take_recorded(from, split.count());
  // Every 32-bit plane at once, so the split reads its plan once a group; the paths on their own.
  std::array<LaneSplit::Plane, kMaxFaceSize * 3 + kAttributes> planes;
  std::size_t plane_count = 0;
  each_kept_plane(from, kept, [&](auto* to, const auto* source) {
    using Lane = std::remove_cvref_t<decltype(*to)>;
    if constexpr (sizeof(Lane) == sizeof(std::uint32_t))
      planes[plane_count++] = {reinterpret_cast<std::uint32_t*>(to + count_),
                               reinterpret_cast<const std::uint32_t*>(source + begin)};
    else
      split.apply(to + count_, source + begin);
  });
  split.apply(planes.data(), plane_count);
  count_ += split.count();
}

Level::Level() {
  for (int size = 0; size <= kMaxFaceSize; ++size) batches_[size] = FaceBatch(size);
}

void Level::clear() {
  for (FaceBatch& b : batches_) b.clear();
}

void Level::keep_generations(bool kept) {
  for (FaceBatch& b : batches_) b.keep_generations(kept);
}

std::size_t Level::face_count() const {
  std::size_t n = 0;
  for (const FaceBatch& b : batches_) n += b.count();
  return n;
}

}  // namespace anygeo
