// A laser cutter's sheets: each panel of the last generation in plan, in millimetres, its cut
// paths (outlines, holes, frame openings) and its label, placed panel after panel in rows on as
// many sheets as it takes; then written as SVG or DXF with the cuts and the labels on layers (and
// colours) of their own, as laser software expects.
#pragma once

#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "io/atomic_file.hpp"
#include "io/cut_outline.hpp"
#include "io/scene.hpp"

namespace anygeo {

struct CutPanel {
  std::string label;
  std::vector<Loop> cuts;  // on the sheet, in mm, y up: outlines and holes first, then openings
  std::size_t sheet = 0;   // 0-based
  Point2 label_at{};       // the label's baseline's start
};

struct CutSheet {
  double width = 0, height = 0;  // of one sheet, mm; sheet k lies at x = k * (width + kSheetGap)
  std::size_t sheets = 0;
  std::vector<CutPanel> panels;
  CutSheetReport report;
  static constexpr double kSheetGap = 20;    // between the sheets in the drawing
  static constexpr double kLabelHeight = 3;  // mm: legible engraved, small beside a panel
  double sheet_x(std::size_t sheet) const { return static_cast<double>(sheet) * (width + kSheetGap); }
};

// The scene's faces by panel (`labels` by root, a facade's; one label: every face one panel).
// Throws std::runtime_error for a panel larger than a sheet, naming it and the sizes.
CutSheet lay_out_cut_sheet(const Scene& scene, const std::vector<std::string>& labels,
                           const CutSheetSettings& settings);

void write_cut_sheet_svg(const CutSheet& sheet, const std::string& title, AtomicFile& file);
void write_cut_sheet_dxf(const CutSheet& sheet, AtomicFile& file);

}  // namespace anygeo
