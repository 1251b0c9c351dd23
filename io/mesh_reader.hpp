// Input meshes for `--start` and facades: the faces of a Wavefront OBJ (n-gons; `v` and `f`, with
// `f a/b/c` and negative indices; everything else skipped) or of a PLY (ascii or binary, either
// byte order; vertex x y z as any numeric type; face vertex_indices as a list). Each face becomes a
// start face, in file order.
#pragma once

#include <string>
#include <vector>

#include "program/bytecode.hpp"

namespace anygeo {

// Throws std::runtime_error("mesh.obj:12: a face refers to vertex 9, but there are 8") and the
// like: the file, the line (OBJ, PLY header) or element (PLY body), and what is wrong.
std::vector<Face> read_mesh(const std::string& path);

}  // namespace anygeo
