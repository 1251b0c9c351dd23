#include "studio/mesh_encoding.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace anygeo::studio {

void StudioMesh::prepare(std::size_t face_count, std::size_t corner_count, bool exact_counts) {
  if (corner_count < 3 * face_count) throw std::logic_error("a face has fewer than 3 corners");
  faces = face_count;
  corners = corner_count;
  exact = exact_counts;
  // Cleared first, so that growing moves nothing over from the earlier run.
  each_array([](auto& array, std::size_t n) {
    array.clear();
    array.resize(n);
  });
}

void StudioMesh::cut(std::size_t face_count, std::size_t corner_count) {
  faces = face_count;
  corners = corner_count;
  each_array([](auto& array, std::size_t n) { array.resize(n); });
}

StudioMeshSink::StudioMeshSink(StudioMesh& mesh, int generation, bool materials)
    : mesh_(mesh),
      generation_(generation),
      materials_(materials),
      lane_area_(kVectorLanes),
      lane_perimeter_(kVectorLanes),
      lane_jaggedness_(kVectorLanes),
      lane_non_finite_(kVectorLanes) {}

void StudioMeshSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != generation_) return;
  const int size = batch.size();
  const std::size_t stride = static_cast<std::size_t>(size) * 3, at = positions_.size();
  positions_.resize(at + count * stride);
  for (int p = 0; p < size * 3; ++p) {
    const float* plane = batch.plane(p) + begin;
    float* to = positions_.data() + at + p;
    for (std::size_t i = 0; i < count; ++i) to[i * stride] = plane[i];
  }
  sizes_.insert(sizes_.end(), count, static_cast<std::uint8_t>(size));
  for (std::size_t i = begin; i < begin + count; ++i)
    generations_.push_back(static_cast<std::uint8_t>(batch.generation_made_in(i, generation)));
  rules_.insert(rules_.end(), batch.rule() + begin, batch.rule() + begin + count);
  roots_.insert(roots_.end(), batch.root() + begin, batch.root() + begin + count);
  if (materials_)
    face_materials_.insert(face_materials_.end(), batch.material() + begin, batch.material() + begin + count);
  else
    face_materials_.insert(face_materials_.end(), count, kNoMaterial);
  // The measures that --stats folds into its extremes, kept face by face (the same bits).
  const FaceMeasures out{lane_area_.data(), lane_perimeter_.data(), lane_jaggedness_.data(), lane_non_finite_.data()};
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes) {
    const std::size_t n = std::min(kVectorLanes, begin + count - at);
    measure_faces(batch, at, n, out);
    areas_.insert(areas_.end(), lane_area_.begin(), lane_area_.begin() + n);
    jaggedness_.insert(jaggedness_.end(), lane_jaggedness_.begin(), lane_jaggedness_.begin() + n);
  }
}

std::unique_ptr<Sink> StudioMeshSink::fork() {
  return std::make_unique<StudioMeshSink>(mesh_, generation_, materials_);
}

void StudioMeshSink::sequence(Sink& sink) {
  auto& part = static_cast<StudioMeshSink&>(sink);
  part.face_at_ = face_at_;
  part.corner_at_ = corner_at_;
  face_at_ += part.sizes_.size();
  corner_at_ += part.positions_.size() / 3;
  if (face_at_ > mesh_.faces || corner_at_ > mesh_.corners)
    throw std::logic_error("the run made more faces than were predicted");
}

// In parallel with the other parts: each writes its own ranges of the arrays.
void StudioMeshSink::finish(Sink& sink) {
  auto& part = static_cast<StudioMeshSink&>(sink);
  const std::size_t faces = part.sizes_.size(), f = part.face_at_;
  std::copy(part.positions_.begin(), part.positions_.end(), mesh_.positions.begin() + part.corner_at_ * 3);
  std::copy(part.sizes_.begin(), part.sizes_.end(), mesh_.face_sizes.begin() + f);
  std::copy(part.generations_.begin(), part.generations_.end(), mesh_.face_generation.begin() + f);
  std::copy(part.rules_.begin(), part.rules_.end(), mesh_.face_rule.begin() + f);
  std::copy(part.roots_.begin(), part.roots_.end(), mesh_.face_root.begin() + f);
  std::copy(part.face_materials_.begin(), part.face_materials_.end(), mesh_.face_material.begin() + f);
  std::copy(part.areas_.begin(), part.areas_.end(), mesh_.face_area.begin() + f);
  std::copy(part.jaggedness_.begin(), part.jaggedness_.end(), mesh_.face_jaggedness.begin() + f);
  // A face of n corners from corner c: n - 2 fan triangles, n edges. Before this part, the run
  // made corner_at_ corners in face_at_ faces, so corner_at_ - 2 * face_at_ triangles.
  auto corner = static_cast<std::uint32_t>(part.corner_at_);
  std::uint32_t* triangle = mesh_.triangles.data() + (part.corner_at_ - 2 * f) * 3;
  std::uint32_t* edge = mesh_.outline.data() + part.corner_at_ * 2;
  for (std::size_t i = 0; i < faces; ++i) {
    const std::uint32_t n = part.sizes_[i];
    for (std::uint32_t k = 1; k + 1 < n; ++k) {
      *triangle++ = corner;
      *triangle++ = corner + k;
      *triangle++ = corner + k + 1;
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      *edge++ = corner + k;
      *edge++ = corner + (k + 1 == n ? 0 : k + 1);
    }
    corner += n;
  }
}

void StudioMeshSink::join(Sink& sink) {
  auto& part = static_cast<StudioMeshSink&>(sink);
  part.positions_.clear();
  part.areas_.clear();
  part.jaggedness_.clear();
  part.sizes_.clear();
  part.generations_.clear();
  part.rules_.clear();
  part.roots_.clear();
  part.face_materials_.clear();
}

void StudioMeshSink::close() {
  if (!mesh_.exact) return mesh_.cut(face_at_, corner_at_);
  if (face_at_ != mesh_.faces || corner_at_ != mesh_.corners)
    throw std::logic_error("the run made fewer faces than were predicted");
}

namespace {

constexpr std::size_t kPreamble = 16;

std::size_t aligned(std::size_t n) { return (n + 7) / 8 * 8; }

struct ArrayView {
  const char* name;
  const char* type;
  const void* data;
  std::size_t length, element_bytes;
};

template <typename Array>
ArrayView view(const char* name, const char* type, const Array& array) {
  return {name, type, array.data(), array.size(), sizeof(typename Array::value_type)};
}

void put_u32(std::string& out, std::size_t at, std::uint32_t value) {
  for (int b = 0; b < 4; ++b) out[at + b] = static_cast<char>((value >> (8 * b)) & 0xFF);
}

}  // namespace

EncodedMesh encode_mesh(Json header, std::shared_ptr<const StudioMesh> mesh, bool panels) {
  std::vector<ArrayView> arrays;
  if (mesh)
    arrays = {view("positions", "f32", mesh->positions),         view("face_sizes", "u8", mesh->face_sizes),
              view("triangles", "u32", mesh->triangles),         view("outline", "u32", mesh->outline),
              view("face_rule", "u32", mesh->face_rule),         view("face_root", "u32", mesh->face_root),
              view("face_material", "u32", mesh->face_material), view("face_generation", "u8", mesh->face_generation),
              view("face_area", "f32", mesh->face_area),         view("face_jaggedness", "f32", mesh->face_jaggedness)};
  if (mesh && panels) arrays.push_back(view("face_panel", "u32", mesh->face_root));
  // The offsets are written in the header they follow: it is given room until it fits before them.
  std::size_t room = 0;
  std::string text;
  EncodedMesh out;
  for (;;) {
    out.arrays.clear();
    std::size_t at = kPreamble + room;
    Json described = Json::object();
    for (const ArrayView& a : arrays) {
      const std::size_t bytes = a.length * a.element_bytes;
      out.arrays.push_back({at, static_cast<const char*>(a.data), bytes});
      described[a.name] = {{"type", a.type}, {"offset", at}, {"length", a.length}};
      at = aligned(at + bytes);
    }
    out.size = at;
    if (mesh) header["arrays"] = described;
    text = json_text(header);
    if (text.size() <= room) break;
    room = aligned(text.size() + 32);
  }
  text.resize(room, ' ');
  out.head.assign(kPreamble, '\0');
  std::memcpy(out.head.data(), "AGEO", 4);
  put_u32(out.head, 4, kMeshFormatVersion);
  put_u32(out.head, 8, static_cast<std::uint32_t>(room));
  out.head += text;
  out.mesh = std::move(mesh);
  return out;
}

// Little-endian as the host is (x86-64, aarch64): the arrays go out as they lie in memory.
void EncodedMesh::write(std::size_t offset, std::size_t n,
                        const std::function<void(const char*, std::size_t)>& write) const {
  static const char zeros[8] = {};
  const std::size_t end = std::min(size, offset + n);
  const auto span = [&](std::size_t from, const char* data, std::size_t bytes) {  // [from, from + bytes) of the whole
    const std::size_t lo = std::max(offset, from), hi = std::min(end, from + bytes);
    if (lo < hi) write(data + (lo - from), hi - lo);
  };
  span(0, head.data(), head.size());
  for (std::size_t i = 0; i < arrays.size(); ++i) {
    span(arrays[i].offset, arrays[i].data, arrays[i].bytes);
    const std::size_t padded_end = i + 1 < arrays.size() ? arrays[i + 1].offset : size;
    const std::size_t data_end = arrays[i].offset + arrays[i].bytes;
    span(data_end, zeros, padded_end - data_end);
  }
}

std::string EncodedMesh::bytes() const {
  std::string out;
  out.reserve(size);
  write(0, size, [&](const char* data, std::size_t n) { out.append(data, n); });
  return out;
}

}  // namespace anygeo::studio
