// Where the faces of a subdivided start face go in the world. A subdivision runs in a start face's
// own frame, so that the seed's z shift (`+ s`) lifts nodes along that face's normal and
// `length_xy(A)` measures from its centre: every side of a building gets the same ornament. Each
// face that descends from the start face is then mapped by that face's placement.
//
// A face's frame takes its normal by Newell's method (the sum over edges of the cross products'
// components, which is twice the face's vector area): it stays well defined for faces that are
// not quite planar, where the cross product of two edges depends on which two.
#pragma once

#include <array>

#include "program/bytecode.hpp"

namespace anygeo {

struct Placement {
  // world = m * (x, y, z, 1): three rows of four, in double so that rounding happens once.
  std::array<double, 12> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

  // A reflection turns counter-clockwise faces clockwise; writers then reverse the corner order.
  bool mirrors() const;
  std::array<float, 3> apply(const std::array<float, 3>& p) const;
};

// A facade's grid panel: the unit square (where a catalog subdivision starts) rotated by
// `rotate` degrees and mirrored ('x': x -> -x, 'y': y -> -y, 0: not), both exact, then scaled onto
// the rectangle from (x, y) of `width` by `height`, its relief by the mean of the two, and centred there.
Placement panel_placement(double x, double y, double width, double height, char mirror, int rotate);

// A frame whose z runs along `direction` (not zero), its x as close to the world's x as that
// allows: for (0, 0, 1), the world itself.
Placement direction_frame(const std::array<double, 3>& direction);
// The placement's inverse, for a placement that only turns (an orthonormal frame).
std::array<float, 3> unturn(const Placement& frame, const std::array<float, 3>& p);

// The placement of `face`'s frame (origin at its centroid, x along its first edge, z its normal),
// and the face's corners in that frame.
Placement face_frame(const Face& face, Face& local);

}  // namespace anygeo
