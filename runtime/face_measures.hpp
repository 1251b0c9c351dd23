// Area, perimeter and jaggedness of faces, exactly as the seed's Face class computes them
// (getArea, getPerimeter, getJaggedness; *Facade, Any Geometry*, "Class of Face"), in float32:
//   triangleArea = .5 * sqrt(det(x, y)^2 + det(y, z)^2 + det(z, x)^2), det with a column of ones;
//   quads are triangles (1 2 3) + (3 4 1), pentagons (1 2 3) + (3 5 1) + (3 4 5), octagons a fan
//   from corner 1. The seed gives other sizes area 0; anygeo fans them from corner 1 like octagons.
#pragma once

#include <cstddef>

#include "runtime/batch.hpp"

namespace anygeo {

// out[i] = measure of face begin+i, for i < count.
void face_areas(const FaceBatch& batch, std::size_t begin, std::size_t count, float* out);
void face_perimeters(const FaceBatch& batch, std::size_t begin, std::size_t count, float* out);

}  // namespace anygeo
