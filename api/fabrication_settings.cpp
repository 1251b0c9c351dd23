// What the settings of solids and of cut sheets may be, and what a designer is told of the shells
// and sheets written.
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

namespace {

bool positive(double v) { return v > 0 && std::isfinite(v); }

// What solids and cut sheets share: a frame's width, the scale and the minimum feature.
std::string shape_problem(const std::optional<float>& frame, float scale, double min_feature_mm) {
  if (frame && !positive(*frame)) return fmt::format("the frame width must be a number more than 0, got {}", *frame);
  if (!positive(scale)) return fmt::format("the scale must be a number more than 0, got {}", scale);
  if (!(min_feature_mm >= 0 && std::isfinite(min_feature_mm)))
    return fmt::format("the minimum feature must be 0 mm or more, got {}", min_feature_mm);
  return "";
}

// The sheet's margins (io/cut_sheet.cpp) take 10 mm each side: a sheet must hold more than them.
constexpr double kLeastSheetMm = 20;

}  // namespace

std::string solid_settings_problem(const SolidSettings& s) {
  if (s.base) {
    if (!std::isfinite(*s.base)) return fmt::format("the base plane must be a finite z, got {}", *s.base);
    if (s.thickness != 0) return "a solid's back is either the thickness behind each face or the base plane: not both";
  } else if (!positive(s.thickness)) {
    return fmt::format("the thickness must be a number more than 0, got {}", s.thickness);
  }
  return shape_problem(s.frame, s.scale, s.min_feature_mm);
}

std::string cut_sheet_settings_problem(const CutSheetSettings& s) {
  if (std::string problem = shape_problem(s.frame, s.scale, s.min_feature_mm); !problem.empty()) return problem;
  if (!(s.width_mm > kLeastSheetMm && s.height_mm > kLeastSheetMm && std::isfinite(s.width_mm) &&
        std::isfinite(s.height_mm)))
    return fmt::format("a sheet must be more than {} mm each way (it keeps 10 mm margins), got {} x {} mm",
                       kLeastSheetMm, s.width_mm, s.height_mm);
  return "";
}

std::string solid_summary(const std::string& path, const SolidReport& r, const SolidSettings& s) {
  return fmt::format("wrote {}: {} shells, {} triangles, {:.7g} {}^3", path, r.shells, r.triangles, r.volume,
                     units_name(s.units));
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

std::vector<std::string> cut_sheet_warnings(const CutSheetReport& r, const CutSheetSettings& s) {
  std::vector<std::string> warnings;
  if (r.frames_whole)
    warnings.push_back(
        fmt::format("{} faces have no opening: the frame ({} {}) is as wide as the face, or the face's centroid lies "
                    "outside one of its edges",
                    r.frames_whole, *s.frame, units_name(s.units)));
  if (r.narrow)
    warnings.push_back(
        fmt::format("{} of {} frames or openings are narrower than the minimum feature, {} mm: scale up (--scale) or "
                    "make the frames narrower",
                    r.narrow, r.openings, s.min_feature_mm));
  if (!s.frame && r.holes == 0)
    warnings.push_back("nothing is cut but the panels' outlines: give a frame width (--frame-width W) for openings");
  return warnings;
}

}  // namespace anygeo
