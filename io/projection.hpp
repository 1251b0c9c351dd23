// How a scene is seen: rotated by azimuth (about the vertical axis) and elevation (about the
// horizontal), projected orthographically or in perspective, fitted to a picture, faces ordered
// far to near (the painter's algorithm) and shaded by their normals. Azimuth 0, elevation 0 is
// the front elevation: the facade's xy plane, its relief (z) towards the viewer.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "api/anygeo.hpp"
#include "io/scene.hpp"

namespace anygeo {

class Projection {
 public:
  Projection(const Scene& scene, const View& view, double width, double height, double margin);
  // Picture coordinates: x to the right, y down, in the fitted box.
  std::array<double, 2> screen(const std::array<float, 3>& p) const;
  // Faces from the farthest to the nearest, by the depth of their centroid.
  std::vector<std::uint32_t> painter_order() const;
  // 0 (edge-on or unlit) to 1 (facing the light), whichever side faces the viewer.
  float light(std::size_t face) const;

 private:
  glm::dvec3 rotate(const std::array<float, 3>& p) const;  // into view space, depth along +z
  glm::dvec2 project(const glm::dvec3& r) const;
  const Scene& scene_;
  View view_;
  glm::dmat3 rotation_;
  glm::dvec3 center_{0};
  double eye_distance_ = 0;
  double scale_ = 1;
  glm::dvec2 offset_{0};
};

}  // namespace anygeo
