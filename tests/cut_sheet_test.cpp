// Laser-cut sheets: a panel's outline is the boundary of the union of its faces, each shared line
// cut once (T-junctions and last-bit differences welded), holes where faces are missing, frame
// openings as the screens' 3MF frames them; panels laid out on sheets, the same bytes for every
// thread count; the command line's refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <regex>

#include "io/cut_outline.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// Polygons for union_outline: each a list of corners.
struct Polygons {
  std::vector<Point2> corners;
  std::vector<std::uint32_t> starts{0};
  Polygons& add(std::initializer_list<Point2> polygon) {
    corners.insert(corners.end(), polygon);
    starts.push_back(static_cast<std::uint32_t>(corners.size()));
    return *this;
  }
  Polygons& square(double x, double y, double side = 1) {
    return add({{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}});
  }
};

std::vector<Loop> outline_of(const Polygons& p) { return union_outline(p.corners, p.starts, 1e-9); }

TEST(CutOutline, FourSquaresMakeOneOutlineOfFourCornersCounterClockwise) {
  Polygons p;
  p.square(0, 0).square(1, 0).square(0, 1).square(1, 1);
  const std::vector<Loop> loops = outline_of(p);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);  // the corners between the squares lie on straight sides
  EXPECT_DOUBLE_EQ(twice_signed_area(loops[0]), 8.0);
}

TEST(CutOutline, AnEdgeAlongTwoSmallerNeighboursIsSplitWhereTheyMeet) {
  // The rectangle's top runs along both squares' bottoms: a T-junction at (1, 1).
  Polygons p;
  p.add({{0, 0}, {2, 0}, {2, 1}, {0, 1}}).square(0, 1).square(1, 1);
  const std::vector<Loop> loops = outline_of(p);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
  EXPECT_DOUBLE_EQ(twice_signed_area(loops[0]), 8.0);
}

TEST(CutOutline, CornersThatDifferInTheirLastBitsAreOne) {
  Polygons p;
  const double e = 1e-12;
  p.square(0, 0).add({{1 + e, 0 - e}, {2, 0}, {2, 1}, {1 - e, 1 + e}});
  const std::vector<Loop> loops = outline_of(p);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
}

TEST(CutOutline, AMissingFaceIsAHoleAndNeighbouringHolesAreOneCutOnce) {
  Polygons ring;  // 3 x 3 squares without the middle one
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (x != 1 || y != 1) ring.square(x, y);
  std::vector<Loop> loops = outline_of(ring);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_DOUBLE_EQ(twice_signed_area(loops[0]), 18.0);
  EXPECT_DOUBLE_EQ(twice_signed_area(loops[1]), -2.0);  // a hole, clockwise
  Polygons wide;  // 4 x 3 without the two middle ones: their shared side is not cut
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 3; ++y)
      if (y != 1 || x == 0 || x == 3) wide.square(x, y);
  loops = outline_of(wide);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[1].size(), 4u);
  EXPECT_DOUBLE_EQ(twice_signed_area(loops[1]), -4.0);
}

TEST(CutOutline, ClockwiseFacesAndFacesTouchingAtACornerStayLoopsOfTheirOwn) {
  Polygons p;
  p.add({{0, 0}, {0, 1}, {1, 1}, {1, 0}}).square(1, 1);
  const std::vector<Loop> loops = outline_of(p);
  ASSERT_EQ(loops.size(), 2u);
  for (const Loop& loop : loops) {
    EXPECT_EQ(loop.size(), 4u);
    EXPECT_DOUBLE_EQ(twice_signed_area(loop), 2.0);
  }
}

// ---- Files -----------------------------------------------------------------------------------

class CutSheets : public testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }
  std::string write(const std::string& name, const CutSheetSettings& sheet, int threads = 2,
                    const std::string& rules = "rules/q12_t9_p2_o10.rules", int generation = 4,
                    CutSheetReport* report = nullptr) {
    const Compilation<Program> compiled = compile_file(test::source_path(rules));
    RunSettings settings;
    settings.generations = generation;
    settings.threads = threads;
    Plan plan = anygeo::plan(*compiled.value, settings);
    WriterSettings writer_settings = output_settings(plan);
    writer_settings.cut_sheet = sheet;
    Writer writer(path(name), plan, writer_settings);
    execute(plan, {&writer.sink()});
    writer.commit();
    if (report) *report = *writer.cut_sheet_report();
    return test::read_text(path(name));
  }
  static CutSheetSettings framed(float frame, float scale = 93.5f) {
    CutSheetSettings s;
    s.frame = frame;
    s.scale = scale;
    return s;
  }
  test::TempDir dir_{"cut_sheets"};
};

long count(const std::string& text, const std::string& what) {
  const std::regex pattern(what);
  return std::distance(std::sregex_iterator(text.begin(), text.end(), pattern), std::sregex_iterator());
}

TEST_F(CutSheets, EveryFramedFaceIsAnOpeningInsideOneOutlineAsTheScreensFrameThem) {
  CutSheetReport report;
  const std::string svg = write("g4.svg", framed(0.5f), 2, "rules/q12_t9_p2_o10.rules", 4, &report);
  EXPECT_EQ(report.panels, 1u);
  EXPECT_EQ(report.sheets, 1u);
  EXPECT_EQ(report.outlines, 1u);
  EXPECT_EQ(report.holes, 0u);
  // Generation 4's 1028 faces: each framed, or too small for its frame.
  EXPECT_EQ(report.openings + report.frames_whole, 1028u);
  EXPECT_GT(report.openings, 400u);
  EXPECT_EQ(count(svg, "<path "), static_cast<long>(report.outlines + report.openings));
  EXPECT_EQ(count(svg, "<text "), 1);
  EXPECT_NE(svg.find("q12_t9_p2_o10.rules, generation 4</text>"), std::string::npos);
  EXPECT_NE(svg.find("width=\"600.000mm\" height=\"400.000mm\""), std::string::npos);
  // The outline is the start square, 1.0 x 1.0 scaled by 93.5, in the sheet's top left corner
  // within its margins (SVG's y runs down).
  EXPECT_NE(svg.find("<path d=\"M103.500 103.500 L103.500 10.000 L10.000 10.000 L10.000 103.500 Z\"/>"),
            std::string::npos)
      << svg.substr(0, 1200);
}

TEST_F(CutSheets, FacesThatDropLeaveHolesEachCutOnce) {
  CutSheetReport report;
  write("weathered.dxf", CutSheetSettings(), 2, "examples/choices/weathered.rules", 4, &report);
  EXPECT_EQ(report.outlines, 1u);
  EXPECT_GT(report.holes, 0u);
  EXPECT_EQ(report.openings, 0u);
}

TEST_F(CutSheets, ASheetIsTheSameBytesForEveryThreadCount) {
  for (const std::string ext : {".svg", ".dxf"}) {
    const std::string one = write("one" + ext, framed(0.5f), 1);
    EXPECT_EQ(write("two" + ext, framed(0.5f), 2), one) << ext;
  }
}

TEST_F(CutSheets, PanelsGoOnAsManySheetsAsTheyNeedAndOneLargerThanASheetIsRefused) {
  CutSheetSettings small = framed(0.5f, 20);
  small.width_mm = 60;
  small.height_mm = 45;
  EXPECT_THROW(write("big.svg", small), std::runtime_error);
  EXPECT_FALSE(fs::exists(path("big.svg")));
  std::string output;
  const std::string command = std::string(ANYGEO_RUN) + " " +
                              test::source_path("examples/crown-hall/prototype-1.facade") +
                              " --scale 20 --frame-width 0.6 --sheet-size 300x200 --cut-sheet " + path("crown.svg");
  ASSERT_EQ(test::run_command(command, output), 0) << output;
  EXPECT_NE(output.find("wrote " + path("crown.svg") + ": 44 panels on 7 sheets of 300 x 200 mm"), std::string::npos)
      << output;
  const std::string svg = test::read_text(path("crown.svg"));
  EXPECT_EQ(count(svg, "<rect "), 7);
  EXPECT_EQ(count(svg, "<text "), 44);
  EXPECT_NE(svg.find(">prototype-1.facade, panel 44: q5_t4.rules</text>"), std::string::npos);
}

// The extent of every cut path's corners in an SVG sheet: width and height, in mm.
std::array<double, 2> extent_of_cuts(const std::string& svg) {
  const std::regex path("<path d=\"([^\"]*)\""), number(R"(-?[0-9]+\.[0-9]+)");
  std::array<double, 2> low{1e30, 1e30}, high{-1e30, -1e30};
  for (auto p = std::sregex_iterator(svg.begin(), svg.end(), path); p != std::sregex_iterator(); ++p) {
    const std::string d = (*p)[1];
    int axis = 0;
    for (auto n = std::sregex_iterator(d.begin(), d.end(), number); n != std::sregex_iterator(); ++n, axis ^= 1) {
      low[axis] = std::min(low[axis], std::stod(n->str()));
      high[axis] = std::max(high[axis], std::stod(n->str()));
    }
  }
  return {high[0] - low[0], high[1] - low[1]};
}

// A start face three times as tall as it is wide, 40 x 120 mm at scale 40: on a sheet 200 wide and
// 100 tall it fits only lying on its side, and on one 100 x 100 mm not at all.
TEST_F(CutSheets, APanelThatFitsOnlyTurnedAQuarterIsTurnedAndOneThatFitsNeitherWayIsRefused) {
  write_file(path("tall.obj"), "v 0 0 0\nv 1 0 0\nv 1 3 0\nv 0 3 0\nf 1 2 3 4\n");
  const auto run = [&](const std::string& sheet_size, const std::string& name, std::string& output) {
    // From the repository, so that the label names the rules as "rules/q12_t9_p2_o10.rules" wherever it is.
    return test::run_command("cd " + test::source_path("") + " && " + ANYGEO_RUN +
                                 " rules/q12_t9_p2_o10.rules --start " + path("tall.obj") +
                                 " -g 2 --scale 40 --frame-width 0.05 --sheet-size " + sheet_size + " --cut-sheet " +
                                 path(name) + " 2>&1",
                             output);
  };
  std::string upright, turned, refused;
  ASSERT_EQ(run("100x200", "upright.svg", upright), 0) << upright;
  ASSERT_EQ(run("200x100", "turned.svg", turned), 0) << turned;
  EXPECT_EQ(upright.find("turned"), std::string::npos) << upright;
  EXPECT_NE(turned.find("1 panel on 1 sheet of 200 x 100 mm (1 turned a quarter to fit), cut paths: 1 outlines, 0 "
                        "holes, 32 openings"),
            std::string::npos)
      << turned;
  const std::string upright_svg = test::read_text(path("upright.svg")),
                    turned_svg = test::read_text(path("turned.svg"));
  EXPECT_EQ(count(turned_svg, "<path "), count(upright_svg, "<path "));
  const auto standing = extent_of_cuts(upright_svg), lying = extent_of_cuts(turned_svg);
  EXPECT_NEAR(standing[0], 40, 1e-3);
  EXPECT_NEAR(standing[1], 120, 1e-3);
  EXPECT_NEAR(lying[0], 120, 1e-3);
  EXPECT_NEAR(lying[1], 40, 1e-3);
  EXPECT_NE(run("100x100", "neither.svg", refused), 0);
  EXPECT_NE(refused.find("is 70.2 x 124.5 mm with its label (120.0 x 44.5 turned a quarter), more than a 100 x 100 mm "
                         "sheet holds within its 10 mm margins either way"),
            std::string::npos)
      << refused;
  EXPECT_FALSE(fs::exists(path("neither.svg")));
}

TEST_F(CutSheets, BadCutSheetsAreRefusedBeforeAnyFileIsWritten) {
  const std::string rules = test::source_path("rules/q12_t9_p2_o10.rules") + " -g 3 --cut-sheet ";
  const std::pair<std::string, std::string> refused[] = {
      {"x.obj", "a cut sheet is an .svg or a .dxf"},
      {"x.svg --sheet-size 600", "give the width and height in mm, WxH"},
      {"x.svg --sheet-size 600x", "give the width and height in mm, WxH"},
      {"x.svg --sheet-size 10x400", "a sheet must be more than 20 mm each way"},
      {"x.svg --sheet-size nanx400", "a sheet must be more than 20 mm each way"},
      {"x.svg --frame-width -1", "the frame width must be a number more than 0"},
      {"x.svg --scale 0", "the scale must be a number more than 0"},
      {"x.svg --part 1/2", "not with --part"},
      {"x.svg -o " + path("x.svg"), "is -o's file too"},
  };
  for (const auto& [arguments, message] : refused) {
    std::string output;
    EXPECT_NE(test::run_command(std::string(ANYGEO_RUN) + " " + rules + path(arguments), output), 0) << arguments;
    EXPECT_NE(output.find(message), std::string::npos) << arguments << "\n" << output;
    EXPECT_TRUE(fs::is_empty(dir_.path(""))) << arguments;
  }
  std::string output;
  EXPECT_NE(test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") +
                                  " -g 3 --sheet-size 600x400 -o " + path("x.obj"),
                              output),
            0);
  EXPECT_NE(output.find("--sheet-size is the size of --cut-sheet's sheets"), std::string::npos) << output;
}

TEST_F(CutSheets, ACutSheetWithoutFramesOrHolesWarnsThatOnlyOutlinesAreCut) {
  std::string output;
  const std::string command = std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") +
                              " -g 3 --scale 93.5 --cut-sheet " + path("x.svg") + " -o " + path("x.obj");
  ASSERT_EQ(test::run_command(command, output), 0) << output;
  EXPECT_NE(output.find("wrote " + path("x.obj")), std::string::npos) << output;
  EXPECT_NE(output.find("1 panel on 1 sheet of 600 x 400 mm, cut paths: 1 outlines, 0 holes, 0 openings"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("warning: nothing is cut but the panels' outlines"), std::string::npos) << output;
}

}  // namespace
}  // namespace anygeo
