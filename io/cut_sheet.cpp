#include "io/cut_sheet.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/solid_shell.hpp"

namespace anygeo {
namespace {

constexpr double kMargin = 10;     // mm from the sheet's edge: where clamps hold it and many beds stop
constexpr double kGap = 5;         // mm between panels: the kerf and a strip that holds together
constexpr double kLabelGap = 1.5;  // mm between a panel and its label below
// A sans-serif letter's advance, by its height: enough to keep labels from running into each other.
constexpr double kAdvancePerHeight = 0.6;
// Corners closer than this, relative to the coordinates' size, are one: float32 holds 2^-24 of
// it, and a point two faces compute from their own corners differs in a few of its last bits.
constexpr double kWeldPerMagnitude = 0x1p-18;

struct PanelFaces {
  std::vector<Point2> corners;  // in plan, mm
  std::vector<std::uint32_t> starts{0};
  std::vector<Loop> openings;
  double magnitude = 0;
};

Loop clockwise(Loop loop) {
  if (twice_signed_area(loop) > 0) std::reverse(loop.begin(), loop.end());
  return loop;
}

// A quarter turn counter-clockwise about the origin, which keeps every loop's winding.
void turn_quarter(std::vector<Loop>& loops) {
  for (Loop& loop : loops)
    for (Point2& q : loop) q = {-q[1], q[0]};
}

struct Box {
  Point2 low{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Point2 high{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
};

Box box_of(const std::vector<Loop>& loops) {
  Box box;
  for (const Loop& loop : loops)
    for (const Point2& q : loop)
      for (int k = 0; k < 2; ++k) {
        box.low[k] = std::min(box.low[k], q[k]);
        box.high[k] = std::max(box.high[k], q[k]);
      }
  return box;
}

}  // namespace

CutSheet lay_out_cut_sheet(const Scene& scene, const std::vector<std::string>& labels,
                           const CutSheetSettings& settings) {
  CutSheet sheet;
  sheet.width = settings.width_mm;
  sheet.height = settings.height_mm;
  const double mm = millimetres_per_unit(settings.units);
  // The frames a screen's 3MF has over a base (--base --frame-width): found in plan, the back
  // (unused here) far below every face.
  SolidSettings frames;
  frames.base = -std::numeric_limits<float>::max();
  frames.frame = settings.frame;
  frames.scale = settings.scale;
  frames.units = settings.units;
  ShellMaker maker(frames);
  Shell shell;

  std::vector<PanelFaces> panels(std::max<std::size_t>(labels.size(), 1));
  const MeshArrays& faces = scene.faces;
  for (std::size_t f = 0; f < scene.face_count(); ++f) {
    PanelFaces& panel = panels[labels.size() > 1 ? std::min<std::size_t>(faces.root[f], labels.size() - 1) : 0];
    const Corner* corners = faces.positions.data() + scene.starts[f];
    const int size = static_cast<int>(scene.size(f));
    for (int c = 0; c < size; ++c) {
      const float x = corners[c][0] * settings.scale, y = corners[c][1] * settings.scale,
                  z = corners[c][2] * settings.scale;
      panel.corners.push_back({x * mm, y * mm});
      panel.magnitude = std::max({panel.magnitude, std::fabs(x * mm), std::fabs(y * mm), std::fabs(z * mm)});
    }
    panel.starts.push_back(static_cast<std::uint32_t>(panel.corners.size()));
    if (!settings.frame || faces.generation_made[f] != scene.generation) continue;
    const ShellMade made = maker.make(corners, size, true, shell);
    sheet.report.frames_whole += made == ShellMade::frame_whole;
    if (made != ShellMade::frame) continue;
    sheet.report.narrow += maker.narrowest() * mm < settings.min_feature_mm;
    Loop opening;
    for (int c = size; c < 2 * size; ++c) opening.push_back({shell.vertices[c][0] * mm, shell.vertices[c][1] * mm});
    panel.openings.push_back(clockwise(std::move(opening)));
  }

  // Panel after panel in rows from the sheet's top left, a row as tall as its tallest panel.
  double x = kMargin, row_top = sheet.height - kMargin, row_height = 0;
  std::size_t at_sheet = 0;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    PanelFaces& faces_of = panels[p];
    std::vector<Loop> outline =
        union_outline(faces_of.corners, faces_of.starts, std::max(faces_of.magnitude * kWeldPerMagnitude, 1e-9));
    if (outline.empty()) continue;
    CutPanel panel;
    panel.label = p < labels.size() ? labels[p] : std::string();
    for (const Loop& loop : outline) (twice_signed_area(loop) > 0 ? sheet.report.outlines : sheet.report.holes) += 1;
    sheet.report.openings += faces_of.openings.size();
    // A panel and its label below it, as it lies or turned a quarter: turned only where that alone
    // fits it on a sheet, so that panels keep the facade's way up wherever they can.
    const double label_width = kAdvancePerHeight * CutSheet::kLabelHeight * static_cast<double>(panel.label.size());
    const auto size_of = [&](const Box& b) {
      return std::array<double, 2>{std::max(b.high[0] - b.low[0], label_width),
                                   b.high[1] - b.low[1] + kLabelGap + CutSheet::kLabelHeight};
    };
    const auto fits = [&](const std::array<double, 2>& size) {
      return size[0] <= sheet.width - 2 * kMargin && size[1] <= sheet.height - 2 * kMargin;
    };
    Box box = box_of(outline);
    if (const auto as_it_lies = size_of(box); !fits(as_it_lies)) {
      turn_quarter(outline);
      turn_quarter(faces_of.openings);
      box = box_of(outline);
      if (const auto turned = size_of(box); !fits(turned))
        throw std::runtime_error(fmt::format(
            "{} is {:.1f} x {:.1f} mm with its label ({:.1f} x {:.1f} turned a quarter), more than a {} x {} mm sheet "
            "holds within its {} mm margins either way: give a larger sheet (--sheet-size) or a smaller scale",
            panel.label.empty() ? std::string("the panel") : panel.label, as_it_lies[0], as_it_lies[1], turned[0],
            turned[1], sheet.width, sheet.height, kMargin));
      ++sheet.report.turned;
    }
    const Point2 low = box.low, high = box.high;
    const auto [width, height] = size_of(box);
    if (x + width > sheet.width - kMargin) {
      x = kMargin;
      row_top -= row_height + kGap;
      row_height = 0;
    }
    if (row_top - height < kMargin) {
      ++at_sheet;
      x = kMargin;
      row_top = sheet.height - kMargin;
      row_height = 0;
    }
    const double dx = sheet.sheet_x(at_sheet) + x - low[0], dy = row_top - high[1];
    const auto place = [&](const Loop& loop) {
      Loop placed = loop;
      for (Point2& q : placed) q = {q[0] + dx, q[1] + dy};
      panel.cuts.push_back(std::move(placed));
    };
    for (const Loop& loop : outline) place(loop);
    for (const Loop& loop : faces_of.openings) place(loop);
    panel.sheet = at_sheet;
    panel.label_at = {sheet.sheet_x(at_sheet) + x, row_top - (high[1] - low[1]) - kLabelGap - CutSheet::kLabelHeight};
    sheet.panels.push_back(std::move(panel));
    x += width + kGap;
    row_height = std::max(row_height, height);
    faces_of = PanelFaces();  // its corners are not needed again
  }
  sheet.sheets = sheet.panels.empty() ? 0 : at_sheet + 1;
  sheet.report.panels = sheet.panels.size();
  sheet.report.sheets = sheet.sheets;
  return sheet;
}

}  // namespace anygeo
