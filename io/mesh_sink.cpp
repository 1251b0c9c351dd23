#include "io/mesh_sink.hpp"

#include <algorithm>
#include <stdexcept>

#include "api/anygeo.hpp"
#include "runtime/face_geometry.hpp"

namespace anygeo {

const char* weld_name(Weld weld) {
  switch (weld) {
    case Weld::unit: return "unit";
    case Weld::global: return "global";
    case Weld::none: return "none";
  }
  return "unit";
}

std::optional<Weld> weld_named(std::string_view name) {
  for (Weld w : {Weld::unit, Weld::global, Weld::none})
    if (name == weld_name(w)) return w;
  return std::nullopt;
}

void MeshSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != generation_) return;
  const int size = batch.size();
  const std::size_t end = begin + count;
  columns_.face_sizes.insert(columns_.face_sizes.end(), count, static_cast<std::uint8_t>(size));
  columns_.rule.insert(columns_.rule.end(), batch.rule() + begin, batch.rule() + end);
  columns_.root.insert(columns_.root.end(), batch.root() + begin, batch.root() + end);
  if (materials_read_)
    columns_.material.insert(columns_.material.end(), batch.material() + begin, batch.material() + end);
  for (std::size_t i = begin; i < end; ++i)
    columns_.generation_made.push_back(static_cast<std::uint8_t>(batch.generation_made_in(i, generation)));
  if (weld_ != Weld::unit) {  // unwelded, or welded globally at the join: a vertex per corner, in order
    const std::size_t first = columns_.positions.size(), corners = count * static_cast<std::size_t>(size);
    columns_.positions.resize(first + corners);
    for (int c = 0; c < size; ++c) {  // plane by plane, each read in order
      const float *x = batch.plane(c * 3) + begin, *y = batch.plane(c * 3 + 1) + begin,
                  *z = batch.plane(c * 3 + 2) + begin;
      std::array<float, 3>* to = columns_.positions.data() + first + c;
      for (std::size_t i = 0; i < count; ++i) to[i * static_cast<std::size_t>(size)] = {x[i], y[i], z[i]};
    }
    if (indices_kept_)
      for (std::size_t k = first; k < first + corners; ++k)
        columns_.face_corners.push_back(static_cast<std::uint32_t>(k));
    return;
  }
  // A chunk of faces at a time: every corner hashed (its slot fetched) before any is numbered.
  constexpr std::size_t kChunkCorners = 256;
  const std::size_t faces_per_chunk = std::max<std::size_t>(1, kChunkCorners / static_cast<std::size_t>(size));
  std::array<Corner, kChunkCorners + kMaxFaceSize> corners;
  std::array<std::size_t, kChunkCorners + kMaxFaceSize> hashes;
  for (std::size_t first = begin; first < end; first += faces_per_chunk) {
    const std::size_t last = std::min(end, first + faces_per_chunk);
    std::size_t n = 0;
    for (std::size_t i = first; i < last; ++i)
      for (int c = 0; c < size; ++c, ++n) {
        corners[n] = corner_of(batch, i, c);
        hashes[n] = unit_vertices_.fetch(corners[n]);
      }
    for (std::size_t k = 0; k < n; ++k) {
      bool inserted;
      const auto next = static_cast<std::uint32_t>(columns_.positions.size());
      columns_.face_corners.push_back(unit_vertices_.number(corners[k], hashes[k], next, inserted));
      if (inserted) columns_.positions.push_back(corners[k]);
    }
  }
}

void MeshSink::unit_done() {
  unit_vertices_.clear();
  if (unit_ends_.empty() || unit_ends_.back().faces != columns_.face_sizes.size())
    unit_ends_.push_back({columns_.positions.size(), columns_.face_sizes.size(), columns_.face_corners.size()});
}

std::unique_ptr<Sink> MeshSink::fork() { return make_part(); }

void MeshSink::sequence(Sink& sink) {
  auto& part = static_cast<MeshSink&>(sink);
  part.unit_done();  // faces after the last unit_done (there are none from the scheduler) end a unit too
  if (weld_ == Weld::global) return;  // numbered at the join
  part.index_offset_ = vertices_written_;
  vertices_written_ += part.columns_.positions.size();
  faces_written_ += part.columns_.face_sizes.size();
}

void MeshSink::finish(Sink& sink) {
  if (weld_ != Weld::global) static_cast<MeshSink&>(sink).encode();
}

// Keeps only the part's vertices not seen before, unit by unit, and renumbers its faces globally.
void MeshSink::weld_globally(MeshSink& part) {
  std::vector<std::uint64_t> global(part.columns_.positions.size());
  MeshArray<std::array<float, 3>> fresh;
  std::size_t first = 0;
  for (UnitEnd& unit : part.unit_ends_) {
    for (std::size_t v = first; v < unit.vertices; ++v) {
      bool inserted;
      const std::uint64_t next = vertices_written_ + fresh.size();
      if (next > 0xFFFFFFFFull)
        throw std::runtime_error("more than 2^32 distinct vertices: weld per unit instead (--weld unit)");
      global[v] = global_vertices_.number(part.columns_.positions[v], static_cast<std::uint32_t>(next), inserted);
      if (inserted) fresh.push_back(part.columns_.positions[v]);
    }
    first = unit.vertices;
    unit.vertices = fresh.size();
  }
  // Indices are written as offset + local number; with a zero offset they are global numbers.
  for (std::uint32_t& i : part.columns_.face_corners) i = static_cast<std::uint32_t>(global[i]);
  part.columns_.positions = std::move(fresh);
  part.index_offset_ = 0;
  vertices_written_ += part.columns_.positions.size();
  faces_written_ += part.columns_.face_sizes.size();
}

void MeshSink::join(Sink& sink) {
  auto& part = static_cast<MeshSink&>(sink);
  if (weld_ == Weld::global) {
    weld_globally(part);
    part.encode();
  }
  write(part);
  part.columns_.positions.clear();
  part.columns_.face_sizes.clear();
  part.columns_.rule.clear();
  part.columns_.root.clear();
  part.columns_.material.clear();
  part.columns_.generation_made.clear();
  part.columns_.area.clear();
  part.columns_.jaggedness.clear();
  part.columns_.face_corners.clear();
  part.unit_ends_.clear();
  part.bytes_.clear();
  part.unit_vertices_.clear();
}

}  // namespace anygeo
