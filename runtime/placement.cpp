#include "runtime/placement.hpp"

#include <cmath>

#include "runtime/face_geometry.hpp"

namespace anygeo {

bool Placement::mirrors() const {
  const double det =
      m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) + m[2] * (m[4] * m[9] - m[5] * m[8]);
  return det < 0;
}

std::array<float, 3> Placement::apply(const std::array<float, 3>& p) const {
  std::array<float, 3> out;
  for (std::size_t row = 0; row < 3; ++row) {
    const double* r = &m[row * 4];
    out[row] = static_cast<float>(r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + r[3]);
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
  out.m = {width * s[0],
           width * s[1],
           0,
           x + width / 2,
           height * s[2],
           height * s[3],
           0,
           y + height / 2,
           0,
           0,
           (width + height) / 2,
           0};
  return out;
}

namespace {

using Vector = std::array<double, 3>;

double dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vector cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// False, leaving `v` as it was, for a zero vector.
bool normalize(Vector& v) {
  const double length = std::sqrt(dot(v, v));
  if (length == 0) return false;
  for (double& c : v) c /= length;
  return true;
}
// `v` without its part along the unit vector `n`, made unit; false where nothing is left.
bool across(Vector& v, const Vector& n) {
  const double along = dot(v, n);
  for (int k = 0; k < 3; ++k) v[k] -= along * n[k];
  return normalize(v);
}
// A unit vector across `n`: the world's x, or where that runs along n, the world's y.
Vector any_across(const Vector& n) {
  Vector x = std::abs(n[0]) > 0.9 ? Vector{0, 1, 0} : Vector{1, 0, 0};
  across(x, n);
  return x;
}
// The frame with these axes (unit, right-handed) and origin.
Placement frame(const Vector& x, const Vector& n, const Vector& origin) {
  const Vector y = cross(n, x);
  Placement p;
  for (int row = 0; row < 3; ++row) {
    p.m[row * 4 + 0] = x[row];
    p.m[row * 4 + 1] = y[row];
    p.m[row * 4 + 2] = n[row];
    p.m[row * 4 + 3] = origin[row];
  }
  return p;
}

}  // namespace

Placement direction_frame(const std::array<double, 3>& direction) {
  Vector n = direction;
  normalize(n);
  return frame(any_across(n), n, {0, 0, 0});
}

std::array<float, 3> unturn(const Placement& frame, const std::array<float, 3>& p) {
  std::array<float, 3> out;
  for (int axis = 0; axis < 3; ++axis)
    out[axis] = static_cast<float>(frame.m[axis] * p[0] + frame.m[4 + axis] * p[1] + frame.m[8 + axis] * p[2]);
  return out;
}

Placement face_frame(const Face& face, Face& local) {
  const std::size_t n = face.size();
  Vector c{0, 0, 0};
  for (const Corner& a : face)
    for (int k = 0; k < 3; ++k) c[k] += a[k];
  Vector normal = newell_normal(face.data(), n);
  for (double& v : c) v /= static_cast<double>(n);
  if (!normalize(normal)) normal = {0, 0, 1};  // a degenerate face keeps the world's z
  Vector x;
  for (int k = 0; k < 3; ++k) x[k] = static_cast<double>(face[1 % n][k]) - face[0][k];
  if (!across(x, normal)) x = any_across(normal);
  const Placement p = frame(x, normal, c);
  const Vector y = cross(normal, x);
  local.clear();
  for (const auto& corner : face) {
    const Vector d{corner[0] - c[0], corner[1] - c[1], corner[2] - c[2]};
    local.push_back({static_cast<float>(dot(d, x)), static_cast<float>(dot(d, y)), static_cast<float>(dot(d, normal))});
  }
  return p;
}

}  // namespace anygeo
