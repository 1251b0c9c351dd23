#include "io/palette.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "api/anygeo.hpp"

namespace anygeo {

// Day: the seed's white page, faces lit from the upper left, dark joints. Night: a dark sky,
// faces dim, their joints glowing warm.
const Palette& palette(const PictureStyle& style) {
  static constexpr Palette kDay{{1, 1, 1}, {0.1f, 0.1f, 0.12f}, {0.05f, 0.05f, 0.08f}, 0.45, 0.55, 0.45};
  static constexpr Palette kNight{{0.035f, 0.045f, 0.07f}, {0.92f, 0.9f, 0.85f}, {1.0f, 0.82f, 0.5f}, 0.75, 0.25, 0.12};
  return style.night ? kNight : kDay;
}

// Outlines thin enough not to drown faces of a few pixels, never thinner than a hairline.
double outline_width(double w, double h, std::size_t faces) {
  return std::clamp(std::min(w, h) / std::sqrt(static_cast<double>(std::max<std::size_t>(faces, 1))) / 12, 0.2, 1.2);
}

std::string title_of(const PictureStyle& style, const Scene& scene) {
  if (!style.count_in_title) return style.title;
  return fmt::format("{}, {} faces", style.title, to_string(scene.face_count(), true));
}

}  // namespace anygeo
