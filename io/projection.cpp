#include "io/projection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "io/face_normal.hpp"

namespace anygeo {

Projection::Projection(const Scene& scene, const View& view, double width, double height, double margin)
    : scene_(scene), view_(view) {
  const double az = view.azimuth * M_PI / 180, el = view.elevation * M_PI / 180;
  // Ry(az) then Rx(el), applied to (p - centre).
  const double ca = std::cos(az), sa = std::sin(az), ce = std::cos(el), se = std::sin(el);
  const double m[3][3] = {{ca, 0, sa}, {-se * -sa, ce, -se * ca}, {ce * -sa, se, ce * ca}};
  std::copy(&m[0][0], &m[0][0] + 9, &m_[0][0]);

  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& p : scene.corners)
    for (int a = 0; a < 3; ++a) lo[a] = std::min<double>(lo[a], p[a]), hi[a] = std::max<double>(hi[a], p[a]);
  if (scene.corners.empty()) lo = hi = {0, 0, 0};
  double radius = 0;
  for (int a = 0; a < 3; ++a) {
    center_[a] = (lo[a] + hi[a]) / 2;
    radius += (hi[a] - lo[a]) * (hi[a] - lo[a]) / 4;
  }
  radius = std::max(std::sqrt(radius), 1e-9);
  eye_distance_ = 3 * radius;

  double ulo = INFINITY, uhi = -INFINITY, vlo = INFINITY, vhi = -INFINITY;
  for (const auto& p : scene.corners) {
    const auto s = project(rotate(p));
    ulo = std::min(ulo, s[0]), uhi = std::max(uhi, s[0]), vlo = std::min(vlo, s[1]), vhi = std::max(vhi, s[1]);
  }
  if (scene.corners.empty()) ulo = uhi = vlo = vhi = 0;
  const double w = std::max(uhi - ulo, 1e-12), h = std::max(vhi - vlo, 1e-12);
  scale_ = std::min((width - 2 * margin) / w, (height - 2 * margin) / h);
  offset_x_ = (width - w * scale_) / 2 - ulo * scale_;
  offset_y_ = (height - h * scale_) / 2 - vlo * scale_;
}

std::array<double, 3> Projection::rotate(const std::array<float, 3>& p) const {
  const double d[3] = {p[0] - center_[0], p[1] - center_[1], p[2] - center_[2]};
  return {m_[0][0] * d[0] + m_[0][1] * d[1] + m_[0][2] * d[2], m_[1][0] * d[0] + m_[1][1] * d[1] + m_[1][2] * d[2],
          m_[2][0] * d[0] + m_[2][1] * d[1] + m_[2][2] * d[2]};
}

std::array<double, 2> Projection::project(const std::array<double, 3>& r) const {
  const double f = view_.perspective ? eye_distance_ / std::max(eye_distance_ - r[2], 1e-9) : 1.0;
  return {r[0] * f, -r[1] * f};
}

std::array<double, 2> Projection::screen(const std::array<float, 3>& p) const {
  const auto s = project(rotate(p));
  return {s[0] * scale_ + offset_x_, s[1] * scale_ + offset_y_};
}

std::vector<std::uint32_t> Projection::painter_order() const {
  std::vector<double> depth(scene_.face_count());
  for (std::size_t f = 0; f < depth.size(); ++f) {
    double sum = 0;
    for (std::uint32_t c = scene_.starts[f]; c < scene_.starts[f + 1]; ++c) sum += rotate(scene_.corners[c])[2];
    depth[f] = sum / scene_.size(f);
  }
  std::vector<std::uint32_t> order(depth.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return depth[a] < depth[b]; });
  return order;
}

float Projection::light(std::size_t f) const {
  const auto n = newell_normal(scene_, f);  // rotated into the view below
  double v[3];
  for (int r = 0; r < 3; ++r) v[r] = m_[r][0] * n[0] + m_[r][1] * n[1] + m_[r][2] * n[2];
  const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len == 0) return 0.5f;
  // Light from the upper left, in front of the picture.
  const double l[3] = {-0.45, 0.55, 0.70};
  return static_cast<float>(std::abs(v[0] * l[0] + v[1] * l[1] + v[2] * l[2]) / (len * std::sqrt(0.45 * 0.45 + 0.55 * 0.55 + 0.49)));
}

}  // namespace anygeo
