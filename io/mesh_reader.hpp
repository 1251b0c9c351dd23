// Input meshes for `--start` and facades: the faces of a Wavefront OBJ (n-gons; `v` and `f`, with
// `f a/b/c` and negative indices; everything else skipped) or of a PLY (ascii or binary, either
// byte order; vertex x y z as any numeric type; face vertex_indices as a list). Each face becomes a
// start face, in file order.
//
// A building's mesh runs to hundreds of megabytes, so the file is read a piece at a time, never
// whole; what is held is its vertices and the faces made of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo {

// What a mesh may hold; corners per face are the runtime's kMinFaceSize to kMaxFaceSize.
struct MeshLimits {
  // A file that never ends (a device, a pipe, a mistyped /dev/urandom) is refused, not read
  // forever; 4 GiB is twenty times the largest building we have met (200 MB).
  std::uint64_t bytes = std::uint64_t(4) << 30;
  // One line is held at a time: a file without line breaks (/dev/zero, an image) would otherwise
  // be held whole. A face of 64 corners as `f a/b/c ...` takes 2 kB.
  std::size_t line_bytes = std::size_t(1) << 20;
  // The vertex table is held whole while faces refer to it, 12 bytes a vertex: 1.5 GiB.
  std::size_t vertices = std::size_t(1) << 27;
  // The start faces are held whole, 12 bytes a corner and a vector for each face: 1.5 GiB and more.
  std::uint64_t corners = std::uint64_t(1) << 27;
};

// read_mesh (api/anygeo.hpp) reads within MeshLimits{}; this, within others (a test's).
std::vector<Face> read_mesh_within(const std::string& path, const MeshLimits& limits);

}  // namespace anygeo
