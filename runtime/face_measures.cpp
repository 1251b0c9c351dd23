#include "runtime/face_measures.hpp"

#include <cmath>
#include <vector>

namespace anygeo {
namespace {

// The seed's determinant(a, b, c, d, e, f, 1, 1, 1): a*e*i - a*f*h - b*d*i + b*f*g + c*d*h - c*e*g
// with g = h = i = 1 (multiplying by 1 is exact, so the factor is left out).
inline float determinant(float a, float b, float c, float d, float e, float f) {
  return a * e - a * f - b * d + b * f + c * d - c * e;
}

struct Corner {
  const float* __restrict x;
  const float* __restrict y;
  const float* __restrict z;
};

Corner corner(const FaceBatch& batch, std::size_t begin, int c) {
  return {batch.plane(c * 3) + begin, batch.plane(c * 3 + 1) + begin, batch.plane(c * 3 + 2) + begin};
}

// Adds (or stores, for the first triangle) the area of triangle (a b c) to every lane: the seed
// sums its triangles left to right, and 0 + t is t exactly.
void add_triangle_area(Corner a, Corner b, Corner c, std::size_t n, float* __restrict out, bool first) {
  for (std::size_t i = 0; i < n; ++i) {
    const float dxy = determinant(a.x[i], b.x[i], c.x[i], a.y[i], b.y[i], c.y[i]);
    const float dyz = determinant(a.y[i], b.y[i], c.y[i], a.z[i], b.z[i], c.z[i]);
    const float dzx = determinant(a.z[i], b.z[i], c.z[i], a.x[i], b.x[i], c.x[i]);
    const float t = .5f * std::sqrt(dxy * dxy + dyz * dyz + dzx * dzx);
    out[i] = first ? t : out[i] + t;
  }
}

}  // namespace

void face_areas(const FaceBatch& batch, std::size_t begin, std::size_t n, float* out) {
  auto c = [&](int k) { return corner(batch, begin, k); };
  switch (batch.size()) {
    case 4:
      add_triangle_area(c(0), c(1), c(2), n, out, true);
      add_triangle_area(c(2), c(3), c(0), n, out, false);
      return;
    case 5:
      add_triangle_area(c(0), c(1), c(2), n, out, true);
      add_triangle_area(c(2), c(4), c(0), n, out, false);
      add_triangle_area(c(2), c(3), c(4), n, out, false);
      return;
    default:
      for (int k = 1; k + 1 < batch.size(); ++k) add_triangle_area(c(0), c(k), c(k + 1), n, out, k == 1);
  }
}

void face_perimeters(const FaceBatch& batch, std::size_t begin, std::size_t n, float* __restrict out) {
  for (int k = 0; k < batch.size(); ++k) {
    const Corner a = corner(batch, begin, k), b = corner(batch, begin, (k + 1) % batch.size());
    for (std::size_t i = 0; i < n; ++i) {
      const float dx = b.x[i] - a.x[i], dy = b.y[i] - a.y[i], dz = b.z[i] - a.z[i];
      const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
      out[i] = k == 0 ? d : out[i] + d;
    }
  }
}

}  // namespace anygeo
