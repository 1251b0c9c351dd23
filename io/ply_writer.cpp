#include <fmt/format.h>

#include <bit>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/mesh_writers.hpp"

namespace anygeo {

static_assert(std::endian::native == std::endian::little, "the PLY writer writes memory as little-endian");

void write_ply(const Mesh& mesh, AtomicFile& file, const std::string& comment) {
  file.write(fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment {}\nelement vertex {}\nproperty float x\nproperty float y\n"
      "property float z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
      comment, mesh.vertices.size(), mesh.face_count()));
  file.write(mesh.vertices.data(), mesh.vertices.size() * sizeof(mesh.vertices[0]));
  std::vector<char> block;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t first = mesh.face_starts[f], size = mesh.face_starts[f + 1] - first;
    block.push_back(static_cast<char>(size));  // faces have at most kMaxFaceSize (64) corners
    const char* indices = reinterpret_cast<const char*>(&mesh.indices[first]);
    block.insert(block.end(), indices, indices + size * sizeof(std::uint32_t));
    if (block.size() >= (1 << 20)) {
      file.write(block.data(), block.size());
      block.clear();
    }
  }
  file.write(block.data(), block.size());
  file.commit();
}

}  // namespace anygeo
