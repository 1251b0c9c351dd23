// Area, perimeter and jaggedness of faces, exactly as the seed's Face class computes them
// (getArea, getPerimeter, getJaggedness; *Facade, Any Geometry*, "Class of Face"), in float32:
//   triangleArea = .5 * sqrt(det(x, y)^2 + det(y, z)^2 + det(z, x)^2), det with a column of ones;
//   quads are triangles (1 2 3) + (3 4 1), pentagons (1 2 3) + (3 5 1) + (3 4 5), octagons a fan
//   from corner 1. The seed gives other sizes area 0; anygeo fans them from corner 1 like octagons.
//   perimeter is the sum of Processing's dist() over the edges, from corner 1 round; jaggedness is
//   perimeter / area.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "runtime/batch.hpp"
#include "runtime/seed_fold.hpp"

namespace anygeo {

// Where the measures of a slice of faces go: element i is face begin+i's.
struct FaceMeasures {
  float* area;
  float* perimeter;
  float* jaggedness;
  std::uint8_t* non_finite;  // 1 where a coordinate is NaN or infinite
};

// Measures faces [begin, begin+count), count <= kVectorLanes, in one pass over the batch's
// planes, and returns how many are non-finite. Without `geometry`, only non_finite is written,
// and only where some face is: a return of 0 leaves it as it was.
std::size_t measure_faces(const FaceBatch& batch, std::size_t begin, std::size_t count, const FaceMeasures& out,
                          bool geometry = true);

// The smallest and largest area, perimeter and jaggedness (in that order) of faces
// [begin, begin+count), count from 1 to kVectorLanes, as measure_faces measures
// them, without storing them: what the seed's running fold makes of faces in any order, where no
// perimeter is infinite and no jaggedness NaN. nullopt otherwise (where the order matters, or a
// coordinate is not finite): measure_faces tells.
std::optional<Extremes<3>> fold_face_measures(const FaceBatch& batch, std::size_t begin, std::size_t count);

}  // namespace anygeo
