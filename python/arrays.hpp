// Between the library's arrays and numpy's: meshes out (without copying), start meshes in.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "api/anygeo.hpp"

namespace anygeo::python {

// positions (V x 3 float32), face_sizes (uint8), face_corners, rule, root (uint32), face_starts
// (uint64, each face's first corner): numpy arrays that own the library's buffers.
pybind11::dict to_numpy(MeshArrays&& mesh);

// Faces from (positions, face_sizes, face_corners): ValueError naming the first face that is
// out of shape (a size outside 3..64, a corner index past the positions).
std::vector<Face> faces_of(const pybind11::object& positions, const pybind11::object& face_sizes,
                           const pybind11::object& face_corners);

}  // namespace anygeo::python
