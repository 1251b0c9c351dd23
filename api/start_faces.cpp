// Start faces given as arrays, checked face by face so that a wrong array is named, not run.
#include <fmt/format.h>

#include "api/anygeo.hpp"

namespace anygeo {

std::vector<Face> faces_of_arrays(const float* positions, std::size_t vertices, const std::int64_t* face_sizes,
                                  std::size_t faces, const std::int64_t* face_corners, std::size_t corners) {
  std::vector<Face> out;
  out.reserve(faces);
  std::size_t at = 0;
  for (std::size_t f = 0; f < faces; ++f) {
    const std::int64_t size = face_sizes[f];
    if (size < kMinFaceSize || size > kMaxFaceSize)
      throw std::invalid_argument(
          fmt::format("start: face {} has {} corners; faces have {} to {}", f, size, kMinFaceSize, kMaxFaceSize));
    if (at + static_cast<std::size_t>(size) > corners)
      throw std::invalid_argument(fmt::format("start: face {} needs corners {} to {}, but face_corners has {}", f, at,
                                              at + static_cast<std::size_t>(size) - 1, corners));
    Face& face = out.emplace_back();
    for (std::int64_t k = 0; k < size; ++k, ++at) {
      const std::int64_t v = face_corners[at];
      if (v < 0 || static_cast<std::uint64_t>(v) >= vertices)
        throw std::invalid_argument(
            fmt::format("start: face {} refers to vertex {}, but there are {}", f, v, vertices));
      const float* p = positions + 3 * static_cast<std::size_t>(v);
      face.push_back(std::array<float, 3>{p[0], p[1], p[2]});
    }
  }
  if (at != corners)
    throw std::invalid_argument(fmt::format("start: the faces use {} corners, but face_corners has {}", at, corners));
  return out;
}

}  // namespace anygeo
