#include "io/projection.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "runtime/face_geometry.hpp"

namespace anygeo {

static glm::dvec3 vec(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

Projection::Projection(const Scene& scene, const View& view, double width, double height, double margin)
    : scene_(scene), view_(view) {
  // Turn about the vertical (y) axis by the azimuth, then tilt about x by the elevation, so that
  // a positive elevation looks down on the facade from above.
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1), glm::radians(double(view.azimuth)), glm::dvec3(0, 1, 0));
  const glm::dmat4 tilt = glm::rotate(glm::dmat4(1), glm::radians(double(view.elevation)), glm::dvec3(1, 0, 0));
  rotation_ = glm::dmat3(tilt * turn);

  glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
  for (const auto& p : scene.faces.positions) lo = glm::min(lo, vec(p)), hi = glm::max(hi, vec(p));
  if (scene.faces.positions.empty()) lo = hi = glm::dvec3(0);
  center_ = (lo + hi) / 2.0;
  eye_distance_ = 3 * std::max(glm::length(hi - lo) / 2, 1e-9);

  glm::dvec2 plo(HUGE_VAL), phi(-HUGE_VAL);
  for (const auto& p : scene.faces.positions) {
    const glm::dvec2 s = project(rotate(p));
    plo = glm::min(plo, s), phi = glm::max(phi, s);
  }
  if (scene.faces.positions.empty()) plo = phi = glm::dvec2(0);
  const glm::dvec2 size = glm::max(phi - plo, glm::dvec2(1e-12));
  scale_ = std::min((width - 2 * margin) / size.x, (height - 2 * margin) / size.y);
  offset_ = (glm::dvec2(width, height) - size * scale_) / 2.0 - plo * scale_;
}

glm::dvec3 Projection::rotate(const std::array<float, 3>& p) const { return rotation_ * (vec(p) - center_); }

glm::dvec2 Projection::project(const glm::dvec3& r) const {
  const double f = view_.perspective ? eye_distance_ / std::max(eye_distance_ - r.z, 1e-9) : 1.0;
  return {r.x * f, -r.y * f};
}

std::array<double, 2> Projection::screen(const std::array<float, 3>& p) const {
  const glm::dvec2 s = project(rotate(p)) * scale_ + offset_;
  return {s.x, s.y};
}

std::vector<std::uint32_t> Projection::painter_order() const {
  std::vector<double> depth(scene_.face_count());
  for (std::size_t f = 0; f < depth.size(); ++f) {
    double sum = 0;
    for (std::uint32_t c = scene_.starts[f]; c < scene_.starts[f + 1]; ++c) sum += rotate(scene_.faces.positions[c]).z;
    depth[f] = sum / scene_.size(f);
  }
  std::vector<std::uint32_t> order(depth.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return depth[a] < depth[b]; });
  return order;
}

float Projection::light(std::size_t f) const {
  const auto n = newell_normal(&scene_.faces.positions[scene_.starts[f]], scene_.size(f));
  const glm::dvec3 v = rotation_ * glm::dvec3(n[0], n[1], n[2]);
  const double len = glm::length(v);
  if (len == 0) return 0.5f;
  // Light from the upper left, in front of the picture.
  const glm::dvec3 light = glm::normalize(glm::dvec3(-0.45, 0.55, 0.70));
  return static_cast<float>(std::abs(glm::dot(v / len, light)));
}

}  // namespace anygeo
