#include "runtime/batch.hpp"

#include <algorithm>
#include <cstring>

namespace anygeo {

void FaceBatch::reserve(std::size_t faces) {
  if (faces <= capacity_) return;
  const std::size_t capacity = std::max({faces, capacity_ * 2, kVectorLanes});
  const std::size_t stride = (capacity + kPlanePadding - 1) / kPlanePadding * kPlanePadding + kPlanePadding;
  std::unique_ptr<float[]> data(new float[stride * static_cast<std::size_t>(planes())]);
  std::unique_ptr<std::uint32_t[]> attributes(new std::uint32_t[stride * 2]);
  if (count_ > 0) {
    for (int p = 0; p < planes(); ++p)
      std::memcpy(data.get() + p * stride, data_.get() + p * stride_, count_ * sizeof(float));
    for (int a = 0; a < 2; ++a)
      std::memcpy(attributes.get() + a * stride, attributes_.get() + a * stride_, count_ * sizeof(std::uint32_t));
  }
  data_ = std::move(data);
  attributes_ = std::move(attributes);
  capacity_ = capacity;
  stride_ = stride;
}

void FaceBatch::append(const Face& face, std::uint32_t maker, std::uint32_t root) {
  reserve(count_ + 1);
  for (int c = 0; c < size_; ++c)
    for (int axis = 0; axis < 3; ++axis) plane(c * 3 + axis)[count_] = face[c][axis];
  this->maker()[count_] = maker;
  this->root()[count_] = root;
  ++count_;
}

void FaceBatch::append(const FaceBatch& from, std::size_t begin, std::size_t count) {
  reserve(count_ + count);
  for (int p = 0; p < planes(); ++p) std::memcpy(plane(p) + count_, from.plane(p) + begin, count * sizeof(float));
  std::memcpy(maker() + count_, from.maker() + begin, count * sizeof(std::uint32_t));
  std::memcpy(root() + count_, from.root() + begin, count * sizeof(std::uint32_t));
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
