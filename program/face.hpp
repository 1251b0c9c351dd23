// A face outside a batch: its corners in order, each x, y, z in float32 as the seed computes them.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace anygeo {

using Face = std::vector<std::array<float, 3>>;

// Reads the faces of a mesh file (a facade's `mesh`); throws std::runtime_error saying why it cannot.
using MeshReader = std::function<std::vector<Face>(const std::string& path)>;

}  // namespace anygeo
