// A face's geometry, for every layer that needs it: its corners read out of a batch's planes, its
// normal by Newell's method and the signed area of its projection on the xy plane.
//
// Newell's normal (M. E. Newell, as given by Sutherland, Sproull and Schumacker, "A
// Characterization of Ten Hidden-Surface Algorithms", 1974) sums over the edges the cross terms of
// consecutive corners: it is twice the face's vector area, and stays well defined for the faces
// that relief leaves not quite planar, where the cross product of two edges depends on which two.
#pragma once

#include <array>
#include <cstddef>

#include "runtime/batch.hpp"

namespace anygeo {

using Corner = std::array<float, 3>;

inline Corner corner_of(const FaceBatch& batch, std::size_t lane, int corner) {
  return {batch.plane(corner * 3)[lane], batch.plane(corner * 3 + 1)[lane], batch.plane(corner * 3 + 2)[lane]};
}

// In double: rounding happens once, when a caller turns the result into a frame or a shade.
inline std::array<double, 3> newell_normal(const Corner* corners, std::size_t size) {
  std::array<double, 3> n{0, 0, 0};
  for (std::size_t i = 0; i < size; ++i) {
    const Corner& a = corners[i];
    const Corner& b = corners[(i + 1) % size];
    n[0] += (static_cast<double>(a[1]) - b[1]) * (static_cast<double>(a[2]) + b[2]);
    n[1] += (static_cast<double>(a[2]) - b[2]) * (static_cast<double>(a[0]) + b[0]);
    n[2] += (static_cast<double>(a[0]) - b[0]) * (static_cast<double>(a[1]) + b[1]);
  }
  return n;
}

// The shoelace formula: positive where the corners run counter-clockwise seen from +z.
inline double signed_area_xy(const Corner* corners, std::size_t size) {
  double twice = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const Corner& a = corners[i];
    const Corner& b = corners[(i + 1) % size];
    twice += static_cast<double>(a[0]) * b[1] - static_cast<double>(b[0]) * a[1];
  }
  return twice / 2;
}

}  // namespace anygeo
