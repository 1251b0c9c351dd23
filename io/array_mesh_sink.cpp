#include "io/array_mesh_sink.hpp"

#include <fmt/format.h>

#include <sys/mman.h>

#include <algorithm>
#include <new>
#include <stdexcept>

#include "runtime/face_measures.hpp"

namespace anygeo {

// Mapped whole, so that it is aligned to huge pages and goes back to the system when freed.
void* allocate_large(std::size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // a request: where the kernel declines, 4 kB pages serve
  return p;
}

void free_large(void* p, std::size_t bytes) noexcept { munmap(p, bytes); }

namespace {

// Every column the settings keep, with the length `faces` and `corners` give it.
template <typename Fn>
void each_column(MeshArrays& m, const ArraySettings& settings, std::size_t faces, std::size_t corners, Fn fn) {
  fn(m.positions, corners);  // trimmed to the vertices at close(); untouched pages cost nothing
  fn(m.face_sizes, faces);
  if (settings.indexed) {
    fn(m.face_corners, corners);
    fn(m.face_starts, faces);
  }
  fn(m.rule, faces);
  fn(m.root, faces);
  fn(m.material, faces);
  fn(m.generation_made, faces);
  if (settings.measured) {
    fn(m.area, faces);
    fn(m.jaggedness, faces);
  }
}

template <typename To, typename From>
void append(To& to, const From& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// Unindexed, a face's corners are its own vertices, in order: the arrays are not welded.
ArraySettings normalised(ArraySettings settings) {
  if (!settings.indexed) settings.weld = Weld::none;
  return settings;
}

}  // namespace

ArrayMeshSink::ArrayMeshSink(int generation, const ArraySettings& settings, bool materials, MeshArrays& into,
                             MeshCounts counts, bool exact)
    : ArrayMeshSink(generation, settings, materials, &into) {
  exact_ = exact;
  // Cleared first, so that growing moves nothing over from an earlier run; never zeroed.
  each_column(into, settings_, counts.faces, counts.corners, [](auto& column, std::size_t n) {
    column.clear();
    column.resize(n);
  });
  if (!settings_.indexed) {
    into.face_corners.clear();
    into.face_starts.clear();
  }
}

ArrayMeshSink::ArrayMeshSink(int generation, const ArraySettings& settings, bool materials, std::size_t chunk_faces,
                             ArrayOutput::Deliver deliver)
    : ArrayMeshSink(generation, settings, materials, nullptr) {
  chunk_faces_ = std::max<std::size_t>(chunk_faces, 1);
  deliver_ = std::move(deliver);
}

ArrayMeshSink::ArrayMeshSink(int generation, const ArraySettings& settings, bool materials, MeshArrays* whole)
    : MeshSink(generation, normalised(settings).weld, materials), settings_(normalised(settings)), into_(whole) {
  if (!settings_.indexed) keep_no_indices();
  if (!settings_.measured) return;
  for (auto* lane : {&lane_area_, &lane_perimeter_, &lane_jaggedness_}) lane->resize(kVectorLanes);
  lane_non_finite_.resize(kVectorLanes);
}

std::unique_ptr<MeshSink> ArrayMeshSink::make_part() const {
  auto part = std::unique_ptr<ArrayMeshSink>(new ArrayMeshSink(generation(), settings_, has_materials(), into_));
  part->chunk_faces_ = chunk_faces_;
  return part;
}

// The measures that --stats folds into its extremes, kept face by face (the same bits).
void ArrayMeshSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  MeshSink::consume(generation, batch, begin, count);
  if (generation != this->generation() || !settings_.measured) return;
  const FaceMeasures out{lane_area_.data(), lane_perimeter_.data(), lane_jaggedness_.data(), lane_non_finite_.data()};
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes) {
    const std::size_t n = std::min(kVectorLanes, begin + count - at);
    measure_faces(batch, at, n, out);
    columns_.area.insert(columns_.area.end(), lane_area_.begin(), lane_area_.begin() + n);
    columns_.jaggedness.insert(columns_.jaggedness.end(), lane_jaggedness_.begin(), lane_jaggedness_.begin() + n);
  }
}

void ArrayMeshSink::sequence(Sink& sink) {
  MeshSink::sequence(sink);
  if (!into_) return;
  auto& part = static_cast<ArrayMeshSink&>(sink);
  part.face_at_ = face_at_;
  part.corner_at_ = corner_at_;
  face_at_ += part.columns_.face_sizes.size();
  // Unindexed, its vertices are its corners.
  corner_at_ += settings_.indexed ? part.columns_.face_corners.size() : part.columns_.positions.size();
  if (face_at_ > into_->face_sizes.size() || corner_at_ > into_->positions.size())
    throw std::logic_error("the run made more faces than were predicted");
}

// In parallel once the part's place is known (welded per unit, or not at all), or serially after a global weld:
// the part's vertex numbers become the mesh's.
void ArrayMeshSink::encode() {
  if (index_offset_ + columns_.positions.size() > 0xFFFFFFFFull)
    throw std::runtime_error(fmt::format("more than 2^32 vertices ({} and more): too many for 32-bit corner indices",
                                         index_offset_ + columns_.positions.size()));
  const auto offset = static_cast<std::uint32_t>(index_offset_);
  if (!into_) {
    if (offset)
      for (std::uint32_t& i : columns_.face_corners) i += offset;
    index_offset_ = 0;
    return;
  }
  MeshArrays& m = *into_;
  std::copy(columns_.face_sizes.begin(), columns_.face_sizes.end(), m.face_sizes.begin() + face_at_);
  std::copy(columns_.rule.begin(), columns_.rule.end(), m.rule.begin() + face_at_);
  std::copy(columns_.root.begin(), columns_.root.end(), m.root.begin() + face_at_);
  if (has_materials())
    std::copy(columns_.material.begin(), columns_.material.end(), m.material.begin() + face_at_);
  else
    std::fill_n(m.material.begin() + face_at_, columns_.face_sizes.size(), kNoMaterial);
  std::copy(columns_.generation_made.begin(), columns_.generation_made.end(), m.generation_made.begin() + face_at_);
  if (settings_.measured) {
    std::copy(columns_.area.begin(), columns_.area.end(), m.area.begin() + face_at_);
    std::copy(columns_.jaggedness.begin(), columns_.jaggedness.end(), m.jaggedness.begin() + face_at_);
  }
  if (settings_.indexed) {
    std::uint32_t* corners = m.face_corners.data() + corner_at_;
    for (std::size_t i = 0; i < columns_.face_corners.size(); ++i) corners[i] = columns_.face_corners[i] + offset;
    std::uint64_t start = corner_at_;
    for (std::size_t f = 0; f < columns_.face_sizes.size(); ++f) {
      m.face_starts[face_at_ + f] = start;
      start += columns_.face_sizes[f];
    }
  }
  if (weld() != Weld::global)
    std::copy(columns_.positions.begin(), columns_.positions.end(), m.positions.begin() + index_offset_);
}

void ArrayMeshSink::write(MeshSink& sink) {
  auto& part = static_cast<ArrayMeshSink&>(sink);
  if (into_) {
    // Welded globally, the part's vertices are the ones new to the mesh, numbered last.
    if (weld() == Weld::global)
      std::copy(part.columns_.positions.begin(), part.columns_.positions.end(),
                into_->positions.begin() + (vertex_count() - part.columns_.positions.size()));
    return;
  }
  if (settings_.indexed) {
    std::uint64_t start = chunk_.face_corners.size();
    for (std::uint8_t size : part.columns_.face_sizes) {
      chunk_.face_starts.push_back(start);
      start += size;
    }
    append(chunk_.face_corners, part.columns_.face_corners);
  }
  append(chunk_.positions, part.columns_.positions);
  append(chunk_.face_sizes, part.columns_.face_sizes);
  append(chunk_.rule, part.columns_.rule);
  append(chunk_.root, part.columns_.root);
  if (has_materials())
    append(chunk_.material, part.columns_.material);
  else
    chunk_.material.resize(chunk_.material.size() + part.columns_.face_sizes.size(), kNoMaterial);
  append(chunk_.generation_made, part.columns_.generation_made);
  append(chunk_.area, part.columns_.area);
  append(chunk_.jaggedness, part.columns_.jaggedness);
  if (chunk_.face_sizes.size() >= chunk_faces_) {
    deliver_(std::move(chunk_));
    chunk_ = MeshArrays{};
  }
}

void ArrayMeshSink::close() {
  if (into_) {
    if (exact_ && face_at_ != into_->face_sizes.size())
      throw std::logic_error("the run made fewer faces than were predicted");
    // A bound's room that no face took.
    each_column(*into_, settings_, face_at_, corner_at_, [](auto& column, std::size_t n) { column.resize(n); });
    into_->positions.resize(vertex_count());
    return;
  }
  if (!chunk_.face_sizes.empty()) deliver_(std::move(chunk_));
  chunk_ = MeshArrays{};
}

}  // namespace anygeo
