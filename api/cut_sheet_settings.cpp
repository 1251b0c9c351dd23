// What a cut sheet's settings may be, and what a designer is told of the sheets written.
#include <fmt/format.h>

#include <cmath>

#include "api/anygeo.hpp"

namespace anygeo {

// The sheet's margins (io/cut_sheet.cpp) take 10 mm each side: a sheet must hold more than them.
constexpr double kLeastSheetMm = 20;

std::string cut_sheet_settings_problem(const CutSheetSettings& s) {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (s.frame && !positive(*s.frame))
    return fmt::format("the frame width must be a number more than 0, got {}", *s.frame);
  if (!positive(s.scale)) return fmt::format("the scale must be a number more than 0, got {}", s.scale);
  if (!(s.min_feature_mm >= 0 && std::isfinite(s.min_feature_mm)))
    return fmt::format("the minimum feature must be 0 mm or more, got {}", s.min_feature_mm);
  if (!(s.width_mm > kLeastSheetMm && s.height_mm > kLeastSheetMm && std::isfinite(s.width_mm) &&
        std::isfinite(s.height_mm)))
    return fmt::format("a sheet must be more than {} mm each way (it keeps 10 mm margins), got {} x {} mm",
                       kLeastSheetMm, s.width_mm, s.height_mm);
  return "";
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
