// The settings of solids and cut sheets as the library checks them before any face is made, and
// the warnings a designer reads of what was written: each refusal names the setting and its value.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInfinity = std::numeric_limits<float>::infinity();

TEST(FabricationSettings, EachUnitIsNamedAsItIsWrittenAndReadBackAndMeasuredInMillimetres) {
  for (const auto& [units, name, mm] :
       {std::tuple{Units::mm, "mm", 1.0}, std::tuple{Units::cm, "cm", 10.0}, std::tuple{Units::m, "m", 1000.0}}) {
    EXPECT_STREQ(units_name(units), name);
    EXPECT_EQ(units_named(name), units);
    EXPECT_EQ(millimetres_per_unit(units), mm);
  }
  EXPECT_EQ(units_named("in"), std::nullopt);
  EXPECT_EQ(units_named("MM"), std::nullopt);
  EXPECT_EQ(units_named(""), std::nullopt);
}

TEST(FabricationSettings, ASolidNeedsAPositiveThicknessOrAFiniteBaseButNotBoth) {
  SolidSettings s;
  EXPECT_EQ(solid_settings_problem(s), "the thickness must be a number more than 0, got 0");
  s.thickness = -1;
  EXPECT_EQ(solid_settings_problem(s), "the thickness must be a number more than 0, got -1");
  s.thickness = kInfinity;
  EXPECT_EQ(solid_settings_problem(s), "the thickness must be a number more than 0, got inf");
  s.thickness = 0.5f;
  EXPECT_EQ(solid_settings_problem(s), "");
  s.base = 0.0f;
  EXPECT_EQ(solid_settings_problem(s),
            "a solid's back is either the thickness behind each face or the base plane: not both");
  s.thickness = 0;
  EXPECT_EQ(solid_settings_problem(s), "");
  s.base = -2.5f;  // a base above or below: either is a plane
  EXPECT_EQ(solid_settings_problem(s), "");
  s.base = kNaN;
  EXPECT_EQ(solid_settings_problem(s), "the base plane must be a finite z, got nan");
  s.base = -kInfinity;
  EXPECT_EQ(solid_settings_problem(s), "the base plane must be a finite z, got -inf");
}

TEST(FabricationSettings, TheFrameTheScaleAndTheMinimumFeatureAreCheckedAlikeForSolidsAndCutSheets) {
  SolidSettings solid;
  solid.thickness = 1;
  CutSheetSettings sheet;
  const auto both = [&](auto change) {
    SolidSettings s = solid;
    CutSheetSettings c = sheet;
    change(s);
    change(c);
    const std::string problem = solid_settings_problem(s);
    EXPECT_EQ(cut_sheet_settings_problem(c), problem);
    return problem;
  };
  EXPECT_EQ(both([](auto& s) { s.frame = 0.0f; }), "the frame width must be a number more than 0, got 0");
  EXPECT_EQ(both([](auto& s) { s.frame = kNaN; }), "the frame width must be a number more than 0, got nan");
  EXPECT_EQ(both([](auto& s) { s.frame = 0.25f; }), "");
  EXPECT_EQ(both([](auto& s) { s.scale = 0; }), "the scale must be a number more than 0, got 0");
  EXPECT_EQ(both([](auto& s) { s.scale = kInfinity; }), "the scale must be a number more than 0, got inf");
  EXPECT_EQ(both([](auto& s) { s.min_feature_mm = -0.1; }), "the minimum feature must be 0 mm or more, got -0.1");
  EXPECT_EQ(both([](auto& s) { s.min_feature_mm = std::nan(""); }),
            "the minimum feature must be 0 mm or more, got nan");
  EXPECT_EQ(both([](auto& s) { s.min_feature_mm = 0; }), "");
}

TEST(FabricationSettings, ASheetMustHoldMoreThanItsMarginsEachWay) {
  CutSheetSettings s;
  EXPECT_EQ(cut_sheet_settings_problem(s), "");
  for (const auto& [width, height] : {std::pair{20.0, 400.0}, std::pair{600.0, 20.0}, std::pair{-600.0, 400.0},
                                      std::pair{600.0, double(kInfinity)}, std::pair{std::nan(""), 400.0}}) {
    s.width_mm = width;
    s.height_mm = height;
    EXPECT_EQ(cut_sheet_settings_problem(s),
              fmt::format("a sheet must be more than 20 mm each way (it keeps 10 mm margins), got {} x {} mm", width,
                          height));
  }
  s.width_mm = 20.5;
  s.height_mm = 20.5;
  EXPECT_EQ(cut_sheet_settings_problem(s), "");
}

TEST(FabricationSettings, ASolidsReportWarnsOfEachKindOfFaceLeftOutOrChangedOnceInItsOwnWords) {
  SolidSettings s;
  s.thickness = 2;
  s.frame = 0.5f;
  s.units = Units::cm;
  s.min_feature_mm = 0.4;
  SolidReport r;
  r.shells = 10;
  r.low = {0, 0, 0};
  r.high = {3, 1, 0.1f};
  EXPECT_EQ(solid_warnings(r, s), std::vector<std::string>{});
  r.degenerate = 2;
  r.frames_whole = 3;
  r.narrow = 4;
  r.high = {1.5f, 1, 0.1f};  // narrower than the thickness, 2 cm
  EXPECT_EQ(solid_warnings(r, s),
            (std::vector<std::string>{
                "2 faces were left out: they have no area (collinear or repeated corners), cross themselves, or lie "
                "within float32's precision of their back",
                "3 of 10 shells were written whole, not framed: the frame (0.5 cm) is as wide as the face, or the "
                "face's centroid lies outside one of its edges",
                "4 of 10 shells have a wall, frame, opening or face narrower than the minimum feature, 0.4 mm: scale "
                "up (--scale) or thicken",
                "the thickness, 2 cm, is more than the design is wide (1.5 cm)"}));
  // Over a base there is no thickness to compare, and the faces left out are those that stand on it.
  s.thickness = 0;
  s.base = 0.0f;
  r.frames_whole = r.narrow = 0;
  EXPECT_EQ(solid_warnings(r, s), std::vector<std::string>{"2 faces were left out: they have no area (collinear or "
                                                           "repeated corners), cross themselves, stand upright or "
                                                           "touch or cross the base plane"});
  // No shells written: nothing to be wider than.
  s.base.reset();
  s.thickness = 2;
  r = SolidReport();
  EXPECT_EQ(solid_warnings(r, s), std::vector<std::string>{});
}

TEST(FabricationSettings, ACutSheetWarnsOfFramesWithoutOpeningsNarrowCutsAndASheetOfOutlinesAlone) {
  CutSheetSettings s;
  CutSheetReport r;
  r.outlines = 1;
  EXPECT_EQ(cut_sheet_warnings(r, s),
            std::vector<std::string>{
                "nothing is cut but the panels' outlines: give a frame width (--frame-width W) for openings"});
  r.holes = 2;  // a design whose faces drop is cut with holes, not only its outline
  EXPECT_EQ(cut_sheet_warnings(r, s), std::vector<std::string>{});
  s.frame = 1.5f;
  s.units = Units::m;
  r.openings = 40;
  r.frames_whole = 5;
  r.narrow = 6;
  EXPECT_EQ(cut_sheet_warnings(r, s),
            (std::vector<std::string>{"5 faces have no opening: the frame (1.5 m) is as wide as the face, or the "
                                      "face's centroid lies outside one of its edges",
                                      "6 of 40 frames or openings are narrower than the minimum feature, 0.4 mm: "
                                      "scale up (--scale) or make the frames narrower"}));
}

}  // namespace
}  // namespace anygeo
