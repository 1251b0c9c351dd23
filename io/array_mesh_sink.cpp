#include "io/array_mesh_sink.hpp"

#include <fmt/format.h>

#include <sys/mman.h>

#include <algorithm>
#include <new>
#include <stdexcept>

namespace anygeo {

// Mapped whole, so that it is aligned to huge pages and goes back to the system when freed.
void* allocate_large(std::size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // a request: where the kernel declines, 4 kB pages serve
  return p;
}

void free_large(void* p, std::size_t bytes) noexcept { munmap(p, bytes); }

ArrayMeshSink::ArrayMeshSink(int generation, Weld weld, std::uint64_t faces, std::uint64_t corners, bool exact,
                             bool materials)
    : MeshSink(generation, weld, materials), into_(&whole_), exact_(exact) {
  whole_.positions.resize(corners);  // trimmed to the vertices at close(); untouched pages cost nothing
  whole_.face_sizes.resize(faces);
  whole_.face_corners.resize(corners);
  whole_.face_starts.resize(faces);
  whole_.rule.resize(faces);
  whole_.root.resize(faces);
  if (materials) whole_.material.resize(faces);
  whole_.generation_made.resize(faces);
}

ArrayMeshSink::ArrayMeshSink(int generation, Weld weld, std::size_t chunk_faces, Deliver deliver, bool materials)
    : MeshSink(generation, weld, materials),
      chunk_faces_(std::max<std::size_t>(chunk_faces, 1)),
      deliver_(std::move(deliver)) {}

ArrayMeshSink::ArrayMeshSink(int generation, Weld weld, bool materials, MeshArrays* whole)
    : MeshSink(generation, weld, materials), into_(whole) {}

std::unique_ptr<MeshSink> ArrayMeshSink::make_part() const {
  if (into_) return std::unique_ptr<MeshSink>(new ArrayMeshSink(generation(), weld(), has_materials(), into_));
  return std::make_unique<ArrayMeshSink>(generation(), weld(), chunk_faces_, nullptr, has_materials());
}

void ArrayMeshSink::sequence(Sink& sink) {
  MeshSink::sequence(sink);
  if (!into_) return;
  auto& part = static_cast<ArrayMeshSink&>(sink);
  part.face_at_ = face_at_;
  part.corner_at_ = corner_at_;
  face_at_ += part.sizes_.size();
  corner_at_ += part.indices_.size();
  if (face_at_ > into_->face_sizes.size() || corner_at_ > into_->face_corners.size())
    throw std::logic_error("the run made more faces than were predicted");
}

// In parallel once the part's place is known (welded per unit, or not at all), or serially after a global weld:
// the part's vertex numbers become the mesh's.
void ArrayMeshSink::encode() {
  if (index_offset_ + vertices_.size() > 0xFFFFFFFFull)
    throw std::runtime_error(fmt::format("more than 2^32 vertices ({} and more): too many for 32-bit corner indices",
                                         index_offset_ + vertices_.size()));
  const auto offset = static_cast<std::uint32_t>(index_offset_);
  if (!into_) {
    if (offset)
      for (std::uint32_t& i : indices_) i += offset;
    index_offset_ = 0;
    return;
  }
  MeshArrays& m = *into_;
  std::copy(sizes_.begin(), sizes_.end(), m.face_sizes.begin() + face_at_);
  std::copy(rules_.begin(), rules_.end(), m.rule.begin() + face_at_);
  std::copy(roots_.begin(), roots_.end(), m.root.begin() + face_at_);
  if (has_materials()) std::copy(materials_.begin(), materials_.end(), m.material.begin() + face_at_);
  std::copy(generations_made_.begin(), generations_made_.end(), m.generation_made.begin() + face_at_);
  std::uint32_t* corners = m.face_corners.data() + corner_at_;
  for (std::size_t i = 0; i < indices_.size(); ++i) corners[i] = indices_[i] + offset;
  std::uint64_t start = corner_at_;
  for (std::size_t f = 0; f < sizes_.size(); ++f) {
    m.face_starts[face_at_ + f] = start;
    start += sizes_[f];
  }
  if (weld() != Weld::global) std::copy(vertices_.begin(), vertices_.end(), m.positions.begin() + index_offset_);
}

template <typename To, typename From>
void append(To& to, const From& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void ArrayMeshSink::write(MeshSink& sink) {
  auto& part = static_cast<ArrayMeshSink&>(sink);
  if (into_) {
    // Welded globally, the part's vertices are the ones new to the mesh, numbered last.
    if (weld() == Weld::global)
      std::copy(part.vertices_.begin(), part.vertices_.end(),
                into_->positions.begin() + (vertex_count() - part.vertices_.size()));
    return;
  }
  std::uint64_t start = chunk_.face_corners.size();
  for (std::uint8_t size : part.sizes_) {
    chunk_.face_starts.push_back(start);
    start += size;
  }
  append(chunk_.positions, part.vertices_);
  append(chunk_.face_sizes, part.sizes_);
  append(chunk_.face_corners, part.indices_);
  append(chunk_.rule, part.rules_);
  append(chunk_.root, part.roots_);
  append(chunk_.material, part.materials_);
  append(chunk_.generation_made, part.generations_made_);
  if (chunk_.face_sizes.size() >= chunk_faces_) {
    deliver_(std::move(chunk_));
    chunk_ = MeshArrays{};
  }
}

void ArrayMeshSink::close() {
  if (into_) {
    if (exact_ && face_at_ != into_->face_sizes.size())
      throw std::logic_error("the run made fewer faces than were predicted");
    into_->positions.resize(vertex_count());
    // A bound's room that no face took.
    into_->face_sizes.resize(face_at_);
    into_->face_starts.resize(face_at_);
    into_->rule.resize(face_at_);
    into_->root.resize(face_at_);
    if (has_materials()) into_->material.resize(face_at_);
    into_->generation_made.resize(face_at_);
    into_->face_corners.resize(corner_at_);
    return;
  }
  if (!chunk_.face_sizes.empty()) deliver_(std::move(chunk_));
  chunk_ = MeshArrays{};
}

}  // namespace anygeo
