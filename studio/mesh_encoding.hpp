// The page's mesh (docs/studio.md, "The mesh format"): the last generation as the arrays WebGL
// draws, every face's corners in order and not welded (faces are coloured flat), a triangle fan and
// the edges of each face, and what the page colours and picks faces by.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "api/documents.hpp"

namespace anygeo::studio {

struct StudioMesh {
  // The run's last generation as the library records it (ArrayOutput): every face's corners in
  // order, unindexed, with its rule, root, material, generation made, area and jaggedness.
  MeshArrays faces;
  MeshArray<std::uint32_t> triangles;  // (corners - 2 × faces) × 3: each face a fan from its first corner
  MeshArray<std::uint32_t> outline;    // corners × 2: each face's edges, round
  // Writes triangles and outline for the faces. A mesh kept from an earlier run keeps its memory:
  // the arrays are never zeroed, each element is written once.
  void index();
  std::size_t face_count() const { return faces.face_sizes.size(); }
  std::size_t corner_count() const { return faces.positions.size(); }
  std::size_t triangle_count() const { return corner_count() - 2 * face_count(); }
};

// The response in pieces: "AGEO", the version, the header, then the arrays, each at a multiple of
// 8 bytes from the start, read where they lie in the mesh: a large mesh is written to the socket
// from there, not copied twice into fresh memory first (its page faults cost more than the run).
struct EncodedMesh {
  struct Piece {
    std::size_t offset;
    const char* data;
    std::size_t bytes;
  };
  std::string head;  // up to the first array
  std::vector<Piece> arrays;
  std::size_t size = 0;
  std::shared_ptr<const StudioMesh> mesh;  // what the pieces point into

  // Hands bytes [offset, offset + n) to `write`, in pieces; the padding between arrays is zeros.
  void write(std::size_t offset, std::size_t n, const std::function<void(const char*, std::size_t)>& write) const;
};

// The header given, with "arrays" added when there is a mesh. With `panels` (a facade's mesh),
// face_panel too: a facade run gives each face its panel as its root.
EncodedMesh encode_mesh(Json header, std::shared_ptr<const StudioMesh> mesh = nullptr, bool panels = false);

inline constexpr std::uint32_t kMeshFormatVersion = 1;

}  // namespace anygeo::studio
