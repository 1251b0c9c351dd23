#include "runtime/batch.hpp"

#include <algorithm>
#include <cstring>

namespace anygeo {

void FaceBatch::reserve(std::size_t faces) {
  if (faces <= capacity_) return;
  const std::size_t capacity = std::max({faces, capacity_ * 2, kVectorLanes});
  const std::size_t stride = (capacity + kPlanePadding - 1) / kPlanePadding * kPlanePadding + kPlanePadding;
  std::unique_ptr<float[]> data(new float[stride * static_cast<std::size_t>(planes())]);
  for (int p = 0; p < planes(); ++p)
    std::memcpy(data.get() + p * stride, data_.get() + p * stride_, count_ * sizeof(float));
  data_ = std::move(data);
  capacity_ = capacity;
  stride_ = stride;
}

void FaceBatch::append(const Face& face) {
  reserve(count_ + 1);
  for (int c = 0; c < size_; ++c)
    for (int axis = 0; axis < 3; ++axis) plane(c * 3 + axis)[count_] = face[c][axis];
  ++count_;
}

void FaceBatch::append(const FaceBatch& from, std::size_t begin, std::size_t count) {
  reserve(count_ + count);
  for (int p = 0; p < planes(); ++p) std::memcpy(plane(p) + count_, from.plane(p) + begin, count * sizeof(float));
  count_ += count;
}

void FaceBatch::drop_front(std::size_t count) {
  const std::size_t rest = count_ - count;
  if (rest)
    for (int p = 0; p < planes(); ++p) std::memmove(plane(p), plane(p) + count, rest * sizeof(float));
  count_ = rest;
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
