// Every writer's file read back by an independent reader, with the counts checked: ezdxf for
// DXF, assimp for OBJ, PLY and glTF, the Khronos glTF validator, Python's XML parser for SVG,
// and Cairo's PNG decoder for pictures.
#include <cairo.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <regex>

#include "tests/support.hpp"

namespace anygeo {
namespace {

// Subdivision 43, generation 5: 5752 faces with 21320 corners.
constexpr int kFaces = 5752, kCorners = 21320, kTriangles = kCorners - 2 * kFaces;

class Exporters : public testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }
  std::string write(const std::string& name, const std::string& flags = "") {
    std::string out;
    const int status =
        test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") + " -g 5 " +
                              flags + " -o " + path(name),
                          out);
    EXPECT_EQ(status, 0) << out;
    return out;
  }
  static long number_after(const std::string& text, const std::string& label) {
    std::smatch m;
    if (!std::regex_search(text, m, std::regex(label + R"(\s*(\d+))"))) return -1;
    return std::stol(m[1]);
  }
  test::TempDir dir_{"exporters"};
};

TEST_F(Exporters, DxfHoldsATriangleFaceForEachFanTriangleAndALineForEachEdgeOnLayersByRule) {
  write("g5.dxf");
  std::string out;
  ASSERT_EQ(test::run_command("/usr/bin/python3 -c \"import ezdxf; d = ezdxf.readfile('" + path("g5.dxf") +
                                  "'); m = d.modelspace(); print(len(m.query('3DFACE')), len(m.query('LINE')), "
                                  "' '.join(sorted({e.dxf.layer for e in m})))\"",
                              out),
            0)
      << out;
  EXPECT_EQ(out, fmt::format("{} {} g5_O10 g5_P2 g5_Q12 g5_T9\n", kTriangles, kCorners));
}

TEST_F(Exporters, SubdivisionFortyTwoInGenerationNineIsTheSeedsDxfFigure) {
  // "47104 points, 32768 curves and 11776 faces": 11776 3DFACE of 4 points each, 32768 LINE.
  std::string out;
  ASSERT_EQ(test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t1_p2_o10.rules") +
                                  " -g 9 -o " + path("s42.dxf"),
                              out),
            0)
      << out;
  ASSERT_EQ(
      test::run_command("/usr/bin/python3 -c \"import ezdxf; m = ezdxf.readfile('" + path("s42.dxf") +
                            "').modelspace(); f = m.query('3DFACE'); print(len(f), 4 * len(f), len(m.query('LINE')))\"",
                        out),
      0)
      << out;
  EXPECT_EQ(out, "11776 47104 32768\n");
}

TEST_F(Exporters, DxfWithoutOutlinesHoldsNoLines) {
  write("g5.dxf", "--no-outlines");
  std::string out;
  ASSERT_EQ(test::run_command("/usr/bin/python3 -c \"import ezdxf; m = ezdxf.readfile('" + path("g5.dxf") +
                                  "').modelspace(); print(len(m.query('3DFACE')), len(m.query('LINE')))\"",
                              out),
            0)
      << out;
  EXPECT_EQ(out, fmt::format("{} 0\n", kTriangles));
}

TEST_F(Exporters, DxfPassesEzdxfsRecoveryAndAuditWithNothingToFixAndItsHandlesPointAtWhatTheyName) {
  write("g5.dxf");
  std::string out;
  ASSERT_EQ(test::run_command("/usr/bin/python3 -c \"from ezdxf import recover; d, r = recover.readfile('" +
                                  path("g5.dxf") +
                                  "'); a = d.audit(); print(len(r.fixes), len(r.errors), len(a.fixes), len(a.errors), "
                                  "[str(f.message) for f in r.fixes + r.errors + a.fixes + a.errors]); "
                                  "print(d.dimstyles.get('Standard').dxf.get('dimtxsty'))\"",
                              out),
            0)
      << out;
  // The dimension style's text style (group 340) is the file's one STYLE, not whatever memory held.
  EXPECT_EQ(out, "0 0 0 0 []\nStandard\n");
}

TEST_F(Exporters, EveryFormatIsByteIdenticalFromRunToRun) {
  for (const char* name : {"g5.obj", "g5.ply", "g5.dxf", "g5.glb", "g5.svg", "g5.png"}) {
    std::string out;
    const std::string run =
        std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") + " -g 5 -o ";
    ASSERT_EQ(test::run_command(run + path(std::string("first-") + name), out), 0) << out;
    // The same command, with glibc filling each allocation with a pattern: a file that took a byte
    // from memory never written (uninitialised memory is often the same from run to run, but
    // not on every machine) differs.
    ASSERT_EQ(test::run_command("MALLOC_PERTURB_=85 " + run + path(std::string("second-") + name), out), 0) << out;
    EXPECT_TRUE(test::read_text(path(std::string("first-") + name)) ==
                test::read_text(path(std::string("second-") + name)))
        << name;
  }
}

TEST_F(Exporters, AssimpReadsObjPlyAndGlbWithTheFacesTriangulated) {
  for (const char* name : {"g5.obj", "g5.ply", "g5.glb"}) {
    const std::string wrote = write(name);
    std::string info;
    ASSERT_EQ(test::run_command("assimp info " + path(name), info), 0) << info;
    EXPECT_EQ(number_after(info, "Faces:"), kTriangles) << name << "\n" << info;
    if (std::string(name) == "g5.obj") {
      // Assimp makes a mesh of each run of a group: at least one per rule.
      EXPECT_GE(number_after(info, "Meshes:"), 4) << info;
    }
    if (std::string(name) == "g5.ply") {
      std::smatch m;
      ASSERT_TRUE(std::regex_search(wrote, m, std::regex(R"((\d+) vertices)"))) << wrote;
      EXPECT_EQ(number_after(info, "Vertices:"), std::stol(m[1])) << info;
    }
  }
}

TEST_F(Exporters, TheGlbPassesTheKhronosValidatorWithoutErrorsOrWarnings) {
  write("g5.glb", "--color-by rule");
  std::string report;
  ASSERT_EQ(test::run_command("node " + test::source_path("tools/validate_gltf.mjs") + " " + path("g5.glb"), report), 0)
      << report;
  EXPECT_NE(report.find("\"errors\":0,\"warnings\":0"), std::string::npos) << report;
}

TEST_F(Exporters, TheSvgIsWellFormedWithAPolygonPerFace) {
  write("g5.svg");
  std::string out;
  ASSERT_EQ(test::run_command("/usr/bin/python3 -c \"import xml.etree.ElementTree as E; r = E.parse('" +
                                  path("g5.svg") +
                                  "').getroot(); print(len(r.findall('.//{http://www.w3.org/2000/svg}polygon')))\"",
                              out),
            0)
      << out;
  EXPECT_EQ(out, fmt::format("{}\n", kFaces));
}

// Pixels that differ from the corner pixel (the background), as a fraction of the picture.
double coverage(const std::string& png, int& width, int& height, std::uint32_t& background) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  width = cairo_image_surface_get_width(s);
  height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  auto pixel = [&](int x, int y) {
    return *reinterpret_cast<const std::uint32_t*>(data + y * stride + x * 4) & 0xFFFFFF;
  };
  background = pixel(0, 0);
  std::size_t covered = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) covered += pixel(x, y) != background;
  cairo_surface_destroy(s);
  return static_cast<double>(covered) / (static_cast<double>(width) * height);
}

TEST_F(Exporters, APngHasTheAskedSizeAWhiteOrNightBackgroundAndThePatternOnIt) {
  int w, h;
  std::uint32_t background;
  write("day.png", "--size 800x600");
  const double day = coverage(path("day.png"), w, h, background);
  EXPECT_EQ(w, 800);
  EXPECT_EQ(h, 600);
  EXPECT_EQ(background, 0xFFFFFFu);
  EXPECT_GT(day, 0.25);
  EXPECT_LT(day, 0.95);
  write("night.png", "--size 640x480 --night --view 0,0 --color-by jaggedness");
  const double night = coverage(path("night.png"), w, h, background);
  EXPECT_EQ(w, 640);
  EXPECT_LT((background >> 16 & 0xFF) + (background >> 8 & 0xFF) + (background & 0xFF), 3u * 40);
  EXPECT_GT(night, 0.4);  // the front elevation fills its square
}

TEST_F(Exporters, AContactSheetDrawsEachGenerationInItsOwnTile) {
  std::string out;
  ASSERT_EQ(test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") +
                                  " --sheet 1-6 --size 900x600 -o " + path("sheet.png"),
                              out),
            0)
      << out;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path("sheet.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  // Three tiles across, two down: the middle of each tile is drawn on.
  for (int row = 0; row < 2; ++row)
    for (int column = 0; column < 3; ++column) {
      const int x = 150 + 300 * column, y = 40 + 140 + 280 * row;
      EXPECT_NE(*reinterpret_cast<const std::uint32_t*>(data + y * stride + x * 4) & 0xFFFFFF, 0xFFFFFFu)
          << "tile " << row << "," << column;
    }
  cairo_surface_destroy(s);
}

TEST_F(Exporters, PicturesAndFilesThatCannotBeMadeAreRefusedWithAReason) {
  std::string out;
  const std::string run = std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules");
  EXPECT_EQ(test::run_command(run + " -g 2 --sheet 1-3 -o " + path("sheet.obj"), out), 2);
  EXPECT_NE(out.find("--sheet draws a PNG"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(run + " -g 2 --size 10x10 -o " + path("tiny.png"), out), 1);
  EXPECT_NE(out.find("a picture is 16 to 20000 pixels a side"), std::string::npos) << out;
  EXPECT_EQ(test::run_command(run + " -g 2 --view north -o " + path("x.png"), out), 2);
  EXPECT_NE(out.find("expected AZIMUTH,ELEVATION"), std::string::npos) << out;
  EXPECT_TRUE(dir_.empty());
}

}  // namespace
}  // namespace anygeo
