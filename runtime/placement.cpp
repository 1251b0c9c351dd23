#include "runtime/placement.hpp"

#include <cmath>

namespace anygeo {

bool Placement::mirrors() const {
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                     m[2] * (m[4] * m[9] - m[5] * m[8]);
  return det < 0;
}

std::array<float, 3> Placement::apply(const std::array<float, 3>& p) const {
  std::array<float, 3> out;
  for (int row = 0; row < 3; ++row) {
    const double* r = &m[row * 4];
    out[row] = static_cast<float>(r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + r[3]);
  }
  return out;
}

Placement Placement::after(const Placement& first) const {
  Placement out;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) {
      double v = col == 3 ? m[row * 4 + 3] : 0;
      for (int k = 0; k < 3; ++k) v += m[row * 4 + k] * first.m[k * 4 + col];
      out.m[row * 4 + col] = v;
    }
  return out;
}

Placement panel_placement(double x, double y, double width, double height, char mirror, int rotate) {
  double s[4] = {1, 0, 0, 1};  // the symmetry's 2x2 matrix, row by row
  if (rotate == 90) s[0] = 0, s[1] = -1, s[2] = 1, s[3] = 0;
  if (rotate == 180) s[0] = -1, s[3] = -1;
  if (rotate == 270) s[0] = 0, s[1] = 1, s[2] = -1, s[3] = 0;
  if (mirror == 'x') s[0] = -s[0], s[1] = -s[1];
  if (mirror == 'y') s[2] = -s[2], s[3] = -s[3];
  Placement out;
  out.m = {width * s[0], width * s[1], 0, x + width / 2,
           height * s[2], height * s[3], 0, y + height / 2,
           0, 0, (width + height) / 2, 0};
  return out;
}

Placement direction_frame(const std::array<double, 3>& direction) {
  double n[3] = {direction[0], direction[1], direction[2]};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& v : n) v /= length;
  // x: the world's x without its part along n; the world's y where x and n are (nearly) parallel.
  double x[3] = {1, 0, 0};
  if (std::abs(n[0]) > 0.9) x[0] = 0, x[1] = 1;
  const double along = x[0] * n[0] + x[1] * n[1] + x[2] * n[2];
  for (int k = 0; k < 3; ++k) x[k] -= along * n[k];
  const double x_length = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (double& v : x) v /= x_length;
  const double y[3] = {n[1] * x[2] - n[2] * x[1], n[2] * x[0] - n[0] * x[2], n[0] * x[1] - n[1] * x[0]};
  Placement p;
  for (int row = 0; row < 3; ++row) {
    p.m[row * 4 + 0] = x[row];
    p.m[row * 4 + 1] = y[row];
    p.m[row * 4 + 2] = n[row];
    p.m[row * 4 + 3] = 0;
  }
  return p;
}

std::array<float, 3> unturn(const Placement& frame, const std::array<float, 3>& p) {
  std::array<float, 3> out;
  for (int axis = 0; axis < 3; ++axis)
    out[axis] = static_cast<float>(frame.m[axis] * p[0] + frame.m[4 + axis] * p[1] + frame.m[8 + axis] * p[2]);
  return out;
}

Placement face_frame(const Face& face, Face& local) {
  const std::size_t n = face.size();
  double c[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = face[i];
    const auto& b = face[(i + 1) % n];
    for (int k = 0; k < 3; ++k) c[k] += a[k];
    normal[0] += (static_cast<double>(a[1]) - b[1]) * (static_cast<double>(a[2]) + b[2]);
    normal[1] += (static_cast<double>(a[2]) - b[2]) * (static_cast<double>(a[0]) + b[0]);
    normal[2] += (static_cast<double>(a[0]) - b[0]) * (static_cast<double>(a[1]) + b[1]);
  }
  for (double& v : c) v /= static_cast<double>(n);
  auto normalize = [](double* v) {
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length == 0) return false;
    for (int k = 0; k < 3; ++k) v[k] /= length;
    return true;
  };
  if (!normalize(normal)) normal[0] = 0, normal[1] = 0, normal[2] = 1;  // degenerate: keep the world's z
  // x: the first edge with its normal component removed; for a degenerate edge, any direction
  // across the normal.
  double x[3];
  for (int k = 0; k < 3; ++k) x[k] = static_cast<double>(face[1 % n][k]) - face[0][k];
  const double along = x[0] * normal[0] + x[1] * normal[1] + x[2] * normal[2];
  for (int k = 0; k < 3; ++k) x[k] -= along * normal[k];
  if (!normalize(x)) {
    x[0] = std::abs(normal[0]) < 0.9 ? 1 : 0, x[1] = 1 - x[0], x[2] = 0;
    const double a = x[0] * normal[0] + x[1] * normal[1];
    for (int k = 0; k < 3; ++k) x[k] -= a * normal[k];
    normalize(x);
  }
  const double y[3] = {normal[1] * x[2] - normal[2] * x[1], normal[2] * x[0] - normal[0] * x[2],
                       normal[0] * x[1] - normal[1] * x[0]};
  Placement p;
  for (int row = 0; row < 3; ++row) {
    p.m[row * 4 + 0] = x[row];
    p.m[row * 4 + 1] = y[row];
    p.m[row * 4 + 2] = normal[row];
    p.m[row * 4 + 3] = c[row];
  }
  local.clear();
  for (const auto& corner : face) {
    const double d[3] = {corner[0] - c[0], corner[1] - c[1], corner[2] - c[2]};
    local.push_back({static_cast<float>(d[0] * x[0] + d[1] * x[1] + d[2] * x[2]),
                     static_cast<float>(d[0] * y[0] + d[1] * y[1] + d[2] * y[2]),
                     static_cast<float>(d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2])});
  }
  return p;
}

}  // namespace anygeo
