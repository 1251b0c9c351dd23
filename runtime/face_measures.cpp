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
  const float* x;
  const float* y;
  const float* z;
};

Corner corner(const FaceBatch& batch, std::size_t begin, int c) {
  return {batch.plane(c * 3) + begin, batch.plane(c * 3 + 1) + begin, batch.plane(c * 3 + 2) + begin};
}

// Adds (or stores, for the first triangle) the area of triangle (a b c) to every lane: the seed
// sums its triangles left to right, and 0 + t is t exactly.
template <bool First>
void triangle_area(Corner a, Corner b, Corner c, std::size_t n, float* __restrict out) {
  const float *__restrict ax = a.x, *__restrict ay = a.y, *__restrict az = a.z;
  const float *__restrict bx = b.x, *__restrict by = b.y, *__restrict bz = b.z;
  const float *__restrict cx = c.x, *__restrict cy = c.y, *__restrict cz = c.z;
  for (std::size_t i = 0; i < n; ++i) {
    const float dxy = determinant(ax[i], bx[i], cx[i], ay[i], by[i], cy[i]);
    const float dyz = determinant(ay[i], by[i], cy[i], az[i], bz[i], cz[i]);
    const float dzx = determinant(az[i], bz[i], cz[i], ax[i], bx[i], cx[i]);
    const float t = .5f * std::sqrt(dxy * dxy + dyz * dyz + dzx * dzx);
    out[i] = First ? t : out[i] + t;
  }
}
void add_triangle_area(Corner a, Corner b, Corner c, std::size_t n, float* out, bool first) {
  first ? triangle_area<true>(a, b, c, n, out) : triangle_area<false>(a, b, c, n, out);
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
    const float *__restrict ax = a.x, *__restrict ay = a.y, *__restrict az = a.z;
    const float *__restrict bx = b.x, *__restrict by = b.y, *__restrict bz = b.z;
    for (std::size_t i = 0; i < n; ++i) {
      const float dx = bx[i] - ax[i], dy = by[i] - ay[i], dz = bz[i] - az[i];
      const float d = std::sqrt(dx * dx + dy * dy + dz * dz);
      out[i] = k == 0 ? d : out[i] + d;
    }
  }
}

}  // namespace anygeo
