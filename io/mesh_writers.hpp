// Mesh files: Wavefront OBJ (n-gon faces, coordinates as the shortest text that reads back to
// the same float, so no bit is lost) and binary little-endian PLY (float32 vertices). Each commits the file
// when it is complete.
#pragma once

#include <string>

#include "io/atomic_file.hpp"
#include "io/mesh.hpp"

namespace anygeo {

void write_obj(const Mesh& mesh, AtomicFile& file, const std::string& comment);
void write_ply(const Mesh& mesh, AtomicFile& file, const std::string& comment);

}  // namespace anygeo
