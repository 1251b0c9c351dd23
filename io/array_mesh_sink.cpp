#include "io/array_mesh_sink.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace anygeo {

ArrayMeshSink::ArrayMeshSink(int generation, Weld weld, std::size_t chunk_faces, Deliver deliver)
    : MeshSink(generation, weld), chunk_faces_(chunk_faces == 0 ? 1 : chunk_faces), deliver_(std::move(deliver)) {}

void ArrayMeshSink::reserve(std::size_t faces, std::size_t corners) {
  chunk_.positions.reserve(corners);  // welding only takes away; untouched pages cost nothing
  chunk_.face_sizes.reserve(faces);
  chunk_.face_corners.reserve(corners);
  chunk_.rule.reserve(faces);
  chunk_.root.reserve(faces);
}

std::unique_ptr<MeshSink> ArrayMeshSink::make_part() const {
  return std::make_unique<ArrayMeshSink>(generation(), weld(), chunk_faces_, nullptr);
}

// Runs in parallel, once the part's place is known: its vertex numbers become global.
void ArrayMeshSink::encode() {
  if (index_offset_ + vertices_.size() > 0xFFFFFFFFull)
    throw std::runtime_error(fmt::format("more than 2^32 vertices ({} and more): too many for 32-bit corner indices",
                                         index_offset_ + vertices_.size()));
  const auto offset = static_cast<std::uint32_t>(index_offset_);
  if (offset)
    for (std::uint32_t& i : indices_) i += offset;
  index_offset_ = 0;
}

template <typename T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void ArrayMeshSink::write(MeshSink& sink) {
  auto& part = static_cast<ArrayMeshSink&>(sink);
  append(chunk_.positions, part.vertices_);
  append(chunk_.face_sizes, part.sizes_);
  append(chunk_.face_corners, part.indices_);
  append(chunk_.rule, part.makers_);
  append(chunk_.root, part.roots_);
  if (chunk_.face_sizes.size() >= chunk_faces_) {
    deliver_(std::move(chunk_));
    chunk_ = MeshArrays{};
  }
}

void ArrayMeshSink::close() {
  if (!chunk_.face_sizes.empty()) deliver_(std::move(chunk_));
  chunk_ = MeshArrays{};
}

}  // namespace anygeo
