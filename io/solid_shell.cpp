#include "io/solid_shell.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace anygeo {
namespace {

using Flat = std::array<double, 2>;

// A face whose area is below this fraction of its perimeter squared is a sliver no printer makes
// and no triangulation closes: collinear corners, or the area 0 that float32 reaches from
// generation 8 of the catalog on. A square is 1/16; a face 10,000 times longer than wide, 2.5e-5.
constexpr double kLeastAreaPerPerimeter2 = 1e-7;

double cross(const Flat& o, const Flat& a, const Flat& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool within_box(const Flat& a, const Flat& b, const Flat& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
         p[1] <= std::max(a[1], b[1]);
}

// Whether the closed segments ab and cd share a point.
bool segments_meet(const Flat& a, const Flat& b, const Flat& c, const Flat& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within_box(c, d, a)) || (d2 == 0 && within_box(c, d, b)) || (d3 == 0 && within_box(a, b, c)) ||
         (d4 == 0 && within_box(a, b, d));
}

// An outline that crosses or touches itself, or turns straight back on itself at a corner.
bool crosses_itself(const std::vector<Flat>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Flat &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
    if (cross(a, b, c) == 0 && (a[0] - b[0]) * (c[0] - b[0]) + (a[1] - b[1]) * (c[1] - b[1]) > 0) return true;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours across the first corner
      if (segments_meet(a, b, p[j], p[(j + 1) % n])) return true;
    }
  }
  return false;
}

bool in_closed_triangle(const Flat& p, const Flat& a, const Flat& b, const Flat& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

// A square root, not std::hypot: IEEE rounds it correctly everywhere, where libm's hypot differs
// in its last bit from one C library to another (glibc's and WebAssembly's musl), and a frame's
// corners must be the same bits in every build.
double length_of(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

Corner rounded(const std::array<double, 3>& p) {
  return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
}

}  // namespace

ShellMaker::ShellMaker(const SolidSettings& settings) : settings_(settings) {}

// The face's normal and a projection of it that does not cross itself, with top_ reordered so that
// its winding faces away from the back. False for a face with no shell.
bool ShellMaker::project(int size) {
  const std::array<double, 3> n = newell_normal(top_.data(), static_cast<std::size_t>(size));
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  perimeter_ = 0;
  for (int i = 0; i < size; ++i) {
    const Corner &a = top_[i], &b = top_[(i + 1) % size];
    perimeter_ +=
        length_of(static_cast<double>(b[0]) - a[0], static_cast<double>(b[1]) - a[1], static_cast<double>(b[2]) - a[2]);
  }
  least_area_ = kLeastAreaPerPerimeter2 * perimeter_ * perimeter_;
  if (!(length / 2 > least_area_)) return false;
  if (settings_.base) {
    // Dropped onto the base, the shell's outline is the face's in plan, and its top faces away
    // from the base: up where the face is above it.
    const float base = *settings_.base;
    const bool above = top_[0][2] > base;
    for (int i = 0; i < size; ++i)
      if ((top_[i][2] > base) != above || top_[i][2] == base) return false;
    const double area_xy = signed_area_xy(top_.data(), static_cast<std::size_t>(size));
    if ((area_xy > 0) != above) std::reverse(top_.begin(), top_.end());
    normal_ = {0, 0, above ? 1.0 : -1.0};
    return flatten({1, 0, 0}, {0, 1, 0});
  }
  normal_ = {n[0] / length, n[1] / length, n[2] / length};
  // Across the normal first: two axes (u, v) with (u, v, normal) right-handed.
  const std::array<double, 3> abs{std::fabs(normal_[0]), std::fabs(normal_[1]), std::fabs(normal_[2])};
  const int least_axis = abs[0] <= abs[1] ? (abs[0] <= abs[2] ? 0 : 2) : (abs[1] <= abs[2] ? 1 : 2);
  std::array<double, 3> axis{0, 0, 0};
  axis[least_axis] = 1;
  std::array<double, 3> u{normal_[1] * axis[2] - normal_[2] * axis[1], normal_[2] * axis[0] - normal_[0] * axis[2],
                          normal_[0] * axis[1] - normal_[1] * axis[0]};
  const double u_length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= u_length;
  const std::array<double, 3> v{normal_[1] * u[2] - normal_[2] * u[1], normal_[2] * u[0] - normal_[0] * u[2],
                                normal_[0] * u[1] - normal_[1] * u[0]};
  if (flatten(u, v)) return true;
  // A face twisted out of its plane (a quad whose two corners the shift lifts far more than the
  // others) can cross itself seen along its mean normal and not seen along an axis: the plan, the
  // seed's own view, first where the face mostly faces up.
  for (const int k : {2, 0, 1}) {
    if (abs[k] == 0) continue;
    std::array<double, 3> along_u{0, 0, 0}, along_v{0, 0, 0};
    along_u[(k + 1) % 3] = 1;
    along_v[(k + 2) % 3] = 1;
    if (flatten(along_u, along_v)) return true;
  }
  return false;
}

// The corners' coordinates along u and v into flat_, mirrored where they run clockwise there (the
// triangles keep the winding's order, so the shell's orientation is the face's either way);
// false where that outline crosses itself or has no area.
bool ShellMaker::flatten(const std::array<double, 3>& u, const std::array<double, 3>& v) {
  const auto size = top_.size();
  flat_.resize(size);
  for (std::size_t i = 0; i < size; ++i) {
    const double x = top_[i][0], y = top_[i][1], z = top_[i][2];
    flat_[i] = {x * u[0] + y * u[1] + z * u[2], x * v[0] + y * v[1] + z * v[2]};
  }
  double twice = 0;
  for (std::size_t i = 0; i < size; ++i) twice += cross({0, 0}, flat_[i], flat_[(i + 1) % size]);
  if (twice < 0)
    for (Flat& f : flat_) f[1] = -f[1];
  area_ = std::fabs(twice) / 2;
  return area_ > least_area_ && !crosses_itself(flat_);
}

// Ear clipping: each ear a strictly convex corner whose triangle holds no other corner, not even
// on its edges, so that no triangle is a sliver of collinear corners.
bool ShellMaker::triangulate(int size) {
  remaining_.resize(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) remaining_[i] = i;
  ears_.clear();
  while (remaining_.size() > 3) {
    const std::size_t m = remaining_.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const int a = remaining_[(k + m - 1) % m], b = remaining_[k], c = remaining_[(k + 1) % m];
      if (!(cross(flat_[a], flat_[b], flat_[c]) > 0)) continue;
      bool empty = true;
      for (const int r : remaining_)
        if (r != a && r != b && r != c && in_closed_triangle(flat_[r], flat_[a], flat_[b], flat_[c])) empty = false;
      if (!empty) continue;
      ears_.push_back({a, b, c});
      remaining_.erase(remaining_.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) return false;
  }
  ears_.push_back({remaining_[0], remaining_[1], remaining_[2]});
  return cross(flat_[remaining_[0]], flat_[remaining_[1]], flat_[remaining_[2]]) > 0;
}

void ShellMaker::close_solid(int size, Shell& shell) const {
  const auto n = static_cast<std::uint32_t>(size);
  shell.vertices.assign(top_.begin(), top_.end());
  shell.vertices.insert(shell.vertices.end(), back_.begin(), back_.end());
  for (const auto& [a, b, c] : ears_) {
    const auto ua = static_cast<std::uint32_t>(a), ub = static_cast<std::uint32_t>(b),
               uc = static_cast<std::uint32_t>(c);
    shell.triangles.push_back({ua, ub, uc});
    shell.triangles.push_back({n + ua, n + uc, n + ub});
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    shell.triangles.push_back({i, n + i, n + j});
    shell.triangles.push_back({i, n + j, j});
  }
}

// False where the ring would vanish (the frame as wide as the face) or cross itself (the
// centroid outside some edge's line).
bool ShellMaker::close_frame(int size, Shell& shell) {
  Flat centre{0, 0};
  std::array<double, 3> middle{0, 0, 0};
  for (int i = 0; i < size; ++i) {
    for (int k = 0; k < 2; ++k) centre[k] += flat_[i][k] / size;
    for (int k = 0; k < 3; ++k) middle[k] += static_cast<double>(top_[i][k]) / size;
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size; ++i) {
    const Flat &a = flat_[i], &b = flat_[(i + 1) % size];
    nearest = std::min(nearest, cross(a, b, centre) / length_of(b[0] - a[0], b[1] - a[1], 0));
  }
  const double width = *settings_.frame;
  if (!(nearest > width)) return false;
  const double shrink = 1 - width / nearest;
  const auto n = static_cast<std::uint32_t>(size);
  shell.vertices.assign(top_.begin(), top_.end());
  for (int i = 0; i < size; ++i) {
    std::array<double, 3> inner{};
    for (int k = 0; k < 3; ++k) inner[k] = middle[k] + shrink * (static_cast<double>(top_[i][k]) - middle[k]);
    shell.vertices.push_back(rounded(inner));
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (shell.vertices[n + i] == shell.vertices[n + (i + 1) % n] || shell.vertices[n + i] == shell.vertices[i])
      return false;  // the opening rounds away in float32
  shell.vertices.insert(shell.vertices.end(), back_.begin(), back_.end());
  for (std::uint32_t i = 0; i < n; ++i) shell.vertices.push_back(behind(shell.vertices[n + i]));
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n, o = 0, r = n, bo = 2 * n, br = 3 * n;
    shell.triangles.push_back({o + i, o + j, r + j});
    shell.triangles.push_back({o + i, r + j, r + i});
    shell.triangles.push_back({bo + i, br + j, bo + j});
    shell.triangles.push_back({bo + i, br + i, br + j});
    shell.triangles.push_back({o + i, bo + i, bo + j});
    shell.triangles.push_back({o + i, bo + j, o + j});
    shell.triangles.push_back({r + i, br + j, br + i});
    shell.triangles.push_back({r + i, r + j, br + j});
  }
  narrowest_ = std::min({narrowest_, width, shrink * 4 * area_ / perimeter_});
  return true;
}

// The back of a point of the face: on the base, or the thickness behind along the normal.
Corner ShellMaker::behind(const Corner& p) const {
  if (settings_.base) return {p[0], p[1], *settings_.base};
  const double t = settings_.thickness;
  return rounded({p[0] - t * normal_[0], p[1] - t * normal_[1], p[2] - t * normal_[2]});
}

ShellMade ShellMaker::make(const Corner* corners, int size, bool framed, Shell& shell) {
  shell.vertices.clear();
  shell.triangles.clear();
  top_.resize(static_cast<std::size_t>(size));
  back_.resize(static_cast<std::size_t>(size));
  const float scale = settings_.scale;
  for (int i = 0; i < size; ++i) top_[i] = {corners[i][0] * scale, corners[i][1] * scale, corners[i][2] * scale};
  for (int i = 0; i < size; ++i)
    if (top_[i] == top_[(i + 1) % size]) return ShellMade::degenerate;
  if (!project(size) || !triangulate(size)) return ShellMade::degenerate;
  double depth = settings_.thickness;
  if (settings_.base) {
    depth = std::numeric_limits<double>::infinity();
    for (int i = 0; i < size; ++i)
      depth = std::min(depth, std::fabs(static_cast<double>(top_[i][2]) - *settings_.base));
  }
  for (int i = 0; i < size; ++i) {
    back_[i] = behind(top_[i]);
    if (back_[i] == top_[i]) return ShellMade::degenerate;  // thinner than float32 tells apart
  }
  narrowest_ = std::min(depth, 4 * area_ / perimeter_);
  if (framed && settings_.frame) {
    if (close_frame(size, shell)) return ShellMade::frame;
    shell.vertices.clear();
    shell.triangles.clear();
    narrowest_ = std::min(depth, 4 * area_ / perimeter_);
    close_solid(size, shell);
    return ShellMade::frame_whole;
  }
  close_solid(size, shell);
  return ShellMade::solid;
}

void add_solid_report(SolidReport& file, const SolidReport& part, const std::vector<double>& unit_volumes) {
  file.shells += part.shells;
  file.triangles += part.triangles;
  file.degenerate += part.degenerate;
  file.frames_whole += part.frames_whole;
  file.narrow += part.narrow;
  for (const double v : unit_volumes) file.volume += v;
  for (int k = 0; k < 3; ++k) {
    file.low[k] = std::min(file.low[k], part.low[k]);
    file.high[k] = std::max(file.high[k], part.high[k]);
  }
}

SolidReport empty_solid_report() {
  constexpr float kFar = std::numeric_limits<float>::infinity();
  SolidReport report;
  report.low = {kFar, kFar, kFar};
  report.high = {-kFar, -kFar, -kFar};
  return report;
}

double record_shell(SolidReport& report, ShellMade made, const ShellMaker& maker, const Shell& shell,
                    const SolidSettings& settings) {
  if (made == ShellMade::degenerate) {
    ++report.degenerate;
    return 0;
  }
  report.frames_whole += made == ShellMade::frame_whole;
  report.narrow += maker.narrowest() * millimetres_per_unit(settings.units) < settings.min_feature_mm;
  ++report.shells;
  report.triangles += shell.triangles.size();
  for (const Corner& v : shell.vertices)
    for (int k = 0; k < 3; ++k) {
      report.low[k] = std::min(report.low[k], v[k]);
      report.high[k] = std::max(report.high[k], v[k]);
    }
  return shell_volume(shell);
}

// The tetrahedra reach from the shell's first vertex, not the origin: a panel far from the origin
// then loses no digits to cancellation.
double shell_volume(const Shell& shell) {
  if (shell.vertices.empty()) return 0;
  const Corner& o = shell.vertices[0];
  const auto from_o = [&](std::uint32_t v) {
    const Corner& p = shell.vertices[v];
    return std::array<double, 3>{static_cast<double>(p[0]) - o[0], static_cast<double>(p[1]) - o[1],
                                 static_cast<double>(p[2]) - o[2]};
  };
  double six = 0;
  for (const auto& [a, b, c] : shell.triangles) {
    const std::array<double, 3> p = from_o(a), q = from_o(b), r = from_o(c);
    six += p[0] * (q[1] * r[2] - q[2] * r[1]) + p[1] * (q[2] * r[0] - q[0] * r[2]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  return six / 6;
}

}  // namespace anygeo
