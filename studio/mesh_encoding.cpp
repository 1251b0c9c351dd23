#include "studio/mesh_encoding.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace anygeo::studio {

// A face of n corners from corner c: n - 2 fan triangles, n edges. Faces [first, end) start at
// corner `corner`, after `first` faces: so after corner - 2 * first triangles.
static void index_faces(const StudioMesh& mesh, std::size_t first, std::size_t end, std::uint32_t corner,
                        std::uint32_t* triangles, std::uint32_t* outline) {
  std::uint32_t* triangle = triangles + (corner - 2 * first) * 3;
  std::uint32_t* edge = outline + static_cast<std::size_t>(corner) * 2;
  for (std::size_t f = first; f < end; ++f) {
    const std::uint32_t n = mesh.faces.face_sizes[f];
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

// In pieces on every core, as the run itself: written serially, the 11 MB of generation 7's
// triangles and edges cost a tenth of the answer.
void StudioMesh::index() {
  triangles.clear();
  triangles.resize(triangle_count() * 3);
  outline.clear();
  outline.resize(corner_count() * 2);
  constexpr std::size_t kFacesPerPiece = 1 << 15;
  const std::size_t total = face_count();
  const std::size_t pieces =
      std::clamp<std::size_t>(total / kFacesPerPiece, 1, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> helpers;
  std::uint32_t corner = 0;
  std::size_t first = 0;
  for (std::size_t p = 0; p < pieces; ++p) {
    const std::size_t end = total * (p + 1) / pieces;
    const auto piece = [this, first, end, corner] {
      index_faces(*this, first, end, corner, triangles.data(), outline.data());
    };
    if (p + 1 < pieces)
      helpers.emplace_back(piece);
    else
      piece();
    for (std::size_t f = first; f < end; ++f) corner += faces.face_sizes[f];
    first = end;
  }
  for (std::thread& helper : helpers) helper.join();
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

// Points as the page reads them: three floats each, one after another.
ArrayView view(const char* name, const MeshArray<std::array<float, 3>>& points) {
  return {name, "f32", points.data(), points.size() * 3, sizeof(float)};
}

void put_u32(std::string& out, std::size_t at, std::uint32_t value) {
  for (int b = 0; b < 4; ++b) out[at + b] = static_cast<char>((value >> (8 * b)) & 0xFF);
}

}  // namespace

EncodedMesh encode_mesh(Json header, std::shared_ptr<const StudioMesh> mesh, bool panels) {
  std::vector<ArrayView> arrays;
  if (mesh) {
    const MeshArrays& f = mesh->faces;
    arrays = {view("positions", f.positions),
              view("face_sizes", "u8", f.face_sizes),
              view("triangles", "u32", mesh->triangles),
              view("outline", "u32", mesh->outline),
              view("face_rule", "u32", f.rule),
              view("face_root", "u32", f.root),
              view("face_material", "u32", f.material),
              view("face_generation", "u8", f.generation_made),
              view("face_area", "f32", f.area),
              view("face_jaggedness", "f32", f.jaggedness)};
  }
  if (mesh && panels) arrays.push_back(view("face_panel", "u32", mesh->faces.root));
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

}  // namespace anygeo::studio
