// What a solid's settings may be, and what a designer is told of the shells written.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "api/anygeo.hpp"

namespace anygeo {

const char* units_name(Units units) {
  switch (units) {
    case Units::mm: return "mm";
    case Units::cm: return "cm";
    case Units::m: return "m";
  }
  return "mm";
}

std::optional<Units> units_named(std::string_view name) {
  for (const Units u : {Units::mm, Units::cm, Units::m})
    if (name == units_name(u)) return u;
  return std::nullopt;
}

double millimetres_per_unit(Units units) {
  switch (units) {
    case Units::mm: return 1;
    case Units::cm: return 10;
    case Units::m: return 1000;
  }
  return 1;
}

std::string solid_settings_problem(const SolidSettings& s) {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (s.base) {
    if (!std::isfinite(*s.base)) return fmt::format("the base plane must be a finite z, got {}", *s.base);
    if (s.thickness != 0) return "a solid's back is either the thickness behind each face or the base plane: not both";
  } else if (!positive(s.thickness)) {
    return fmt::format("the thickness must be a number more than 0, got {}", s.thickness);
  }
  if (s.frame && !positive(*s.frame))
    return fmt::format("the frame width must be a number more than 0, got {}", *s.frame);
  if (!positive(s.scale)) return fmt::format("the scale must be a number more than 0, got {}", s.scale);
  if (!(s.min_feature_mm >= 0 && std::isfinite(s.min_feature_mm)))
    return fmt::format("the minimum feature must be 0 mm or more, got {}", s.min_feature_mm);
  return "";
}

std::vector<std::string> solid_warnings(const SolidReport& r, const SolidSettings& s) {
  std::vector<std::string> warnings;
  if (r.degenerate)
    warnings.push_back(
        fmt::format("{} faces were left out: they have no area (collinear or repeated corners), "
                    "cross themselves, {}",
                    r.degenerate,
                    s.base ? "stand upright or touch or cross the base plane"
                           : "or lie within float32's precision of their back"));
  if (r.frames_whole)
    warnings.push_back(
        fmt::format("{} of {} shells were written whole, not framed: the frame ({} {}) is as wide as "
                    "the face, or the face's centroid lies outside one of its edges",
                    r.frames_whole, r.shells, *s.frame, units_name(s.units)));
  if (r.narrow)
    warnings.push_back(
        fmt::format("{} of {} shells have a wall, frame, opening or face narrower than the minimum "
                    "feature, {} mm: scale up (--scale) or thicken",
                    r.narrow, r.shells, s.min_feature_mm));
  const double width = std::max(r.high[0] - r.low[0], r.high[1] - r.low[1]);
  if (!s.base && r.shells && s.thickness > width)
    warnings.push_back(fmt::format("the thickness, {} {}, is more than the design is wide ({} {})", s.thickness,
                                   units_name(s.units), width, units_name(s.units)));
  return warnings;
}

}  // namespace anygeo
