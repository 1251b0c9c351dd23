// A face outside a batch: its corners in order, each x, y, z in float32 as the seed computes them.
#pragma once

#include <array>
#include <vector>

namespace anygeo {

using Face = std::vector<std::array<float, 3>>;

}  // namespace anygeo
