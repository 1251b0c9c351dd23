// A face's normal by Newell's method (the sum over edges of the cross terms), robust for the
// non-planar polygons that relief produces; its length is twice the projected area.
#pragma once

#include <array>

#include "io/scene.hpp"

namespace anygeo {

inline std::array<double, 3> newell_normal(const Scene& scene, std::size_t f) {
  std::array<double, 3> n{0, 0, 0};
  const std::uint32_t first = scene.starts[f], size = scene.size(f);
  for (std::uint32_t i = 0; i < size; ++i) {
    const auto& a = scene.corners[first + i];
    const auto& b = scene.corners[first + (i + 1) % size];
    n[0] += (double(a[1]) - b[1]) * (double(a[2]) + b[2]);
    n[1] += (double(a[2]) - b[2]) * (double(a[0]) + b[0]);
    n[2] += (double(a[0]) - b[0]) * (double(a[1]) + b[1]);
  }
  return n;
}

}  // namespace anygeo
