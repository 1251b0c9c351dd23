// Solids for printing: each face's shell closed and consistently oriented (every directed edge
// met once by its reverse), its volume the face's area times the thickness, frames, bases and
// degenerate faces; STL and 3MF the same bytes for every thread count and task size; the
// command line's refusals.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "io/solid_shell.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// Twice the triangle's area vector, along its normal.
std::array<double, 3> triangle_normal(const Corner& a, const Corner& b, const Corner& c) {
  const double ux = static_cast<double>(b[0]) - a[0], uy = static_cast<double>(b[1]) - a[1],
               uz = static_cast<double>(b[2]) - a[2];
  const double vx = static_cast<double>(c[0]) - a[0], vy = static_cast<double>(c[1]) - a[1],
               vz = static_cast<double>(c[2]) - a[2];
  return {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
}

// Every directed edge of a closed, consistently oriented surface is met exactly once by its
// reverse; edges are compared by their corners' coordinates, as STL readers compare them.
bool closed_and_oriented(const std::vector<std::array<Corner, 3>>& triangles) {
  std::map<std::pair<Corner, Corner>, int> edges;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (reverse == edges.end() || reverse->second != count) return false;
  }
  return true;
}

std::vector<std::array<Corner, 3>> triangles_of(const Shell& shell) {
  std::vector<std::array<Corner, 3>> out;
  for (const auto& [a, b, c] : shell.triangles)
    out.push_back({shell.vertices[a], shell.vertices[b], shell.vertices[c]});
  return out;
}

SolidSettings thick(float t) {
  SolidSettings s;
  s.thickness = t;
  return s;
}

TEST(Shells, ASquareIsABoxOfItsAreaTimesTheThicknessClosedAndOrientedOutwards) {
  const Corner square[] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  ShellMaker maker(thick(0.5f));
  Shell shell;
  ASSERT_EQ(maker.make(square, 4, true, shell), ShellMade::solid);
  EXPECT_EQ(shell.vertices.size(), 8u);
  EXPECT_EQ(shell.triangles.size(), 12u);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
  EXPECT_DOUBLE_EQ(shell_volume(shell), 2.0);  // positive: the triangles face outwards
  // The face stays the front, bit for bit; the back lies behind it, against the normal (+z).
  for (int i = 0; i < 4; ++i) EXPECT_EQ(shell.vertices[i], square[i]);
  for (int i = 4; i < 8; ++i) EXPECT_EQ(shell.vertices[i][2], -0.5f);
}

TEST(Shells, ANonConvexFaceIsTriangulatedWithinItsOutline) {
  // An arrowhead, its fourth corner reflex: a fan from the first corner would cover the notch.
  const Corner arrow[] = {{0, 0, 0}, {4, 2, 0}, {0, 4, 0}, {1, 2, 0}};
  ShellMaker maker(thick(1));
  Shell shell;
  ASSERT_EQ(maker.make(arrow, 4, false, shell), ShellMade::solid);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
  EXPECT_DOUBLE_EQ(shell_volume(shell), 6.0);
  for (const auto& t : triangles_of(shell)) {
    if (t[0][2] == 0 && t[1][2] == 0 && t[2][2] == 0) {  // the front: every triangle counter-clockwise
      EXPECT_GT(triangle_normal(t[0], t[1], t[2])[2], 0);
    }
  }
}

TEST(Shells, AFrameIsARingAtLeastItsWidthAroundAnOpeningThrough) {
  const Corner square[] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
  SolidSettings s = thick(1);
  s.frame = 0.5f;
  ShellMaker maker(s);
  Shell shell;
  ASSERT_EQ(maker.make(square, 4, true, shell), ShellMade::frame);
  EXPECT_EQ(shell.vertices.size(), 16u);
  EXPECT_EQ(shell.triangles.size(), 32u);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
  EXPECT_DOUBLE_EQ(shell_volume(shell), 16.0 - 9.0);  // the 3 x 3 opening goes through
  EXPECT_DOUBLE_EQ(maker.narrowest(), 0.5);
}

TEST(Shells, AFrameOfANonConvexFaceShrinksTowardsItsCentroidWithoutCrossingItself) {
  // A pentagon notched at one corner, as the catalog's are at some weights; its centroid sees
  // every edge from inside.
  const Corner notched[] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 3, 0}, {0, 4, 0}};
  SolidSettings s = thick(1);
  s.frame = 0.3f;
  ShellMaker maker(s);
  Shell shell;
  ASSERT_EQ(maker.make(notched, 5, true, shell), ShellMade::frame);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
  // The centroid (2, 2.2) is nearest the notch's edges, 1.6 / sqrt(5) away: the opening is the
  // pentagon (area 14) scaled by 1 - 0.3 / that.
  const double shrink = 1 - 0.3 / (1.6 / std::sqrt(5.0));
  EXPECT_NEAR(shell_volume(shell), 14 * (1 - shrink * shrink), 1e-5);
}

TEST(Shells, AFrameAsWideAsTheFaceOrAKeptFaceIsWrittenWhole) {
  const Corner square[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  SolidSettings s = thick(1);
  s.frame = 0.5f;  // the opening would vanish
  ShellMaker maker(s);
  Shell shell;
  EXPECT_EQ(maker.make(square, 4, true, shell), ShellMade::frame_whole);
  EXPECT_DOUBLE_EQ(shell_volume(shell), 1.0);
  EXPECT_EQ(maker.make(square, 4, false, shell), ShellMade::solid);
}

TEST(Shells, DegenerateFacesMakeNoShell) {
  ShellMaker maker(thick(1));
  Shell shell;
  const Corner collinear[] = {{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
  const Corner repeated[] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Corner bowtie[] = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  const Corner spike[] = {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  EXPECT_EQ(maker.make(collinear, 3, true, shell), ShellMade::degenerate);
  EXPECT_EQ(maker.make(repeated, 4, true, shell), ShellMade::degenerate);
  EXPECT_EQ(maker.make(bowtie, 4, true, shell), ShellMade::degenerate);
  EXPECT_EQ(maker.make(spike, 4, true, shell), ShellMade::degenerate);
  EXPECT_TRUE(shell.triangles.empty());
  ShellMaker hair(thick(1e-12f));  // a back float32 cannot tell from the face
  const Corner far[] = {{1000, 0, 1000}, {1001, 0, 1000}, {1001, 1, 1000}};
  EXPECT_EQ(hair.make(far, 3, true, shell), ShellMade::degenerate);
}

// A corner on another edge, or an edge along another: either end of either edge, as the outline
// runs either way round. A triangulation of such an outline has triangles of no area.
TEST(Shells, AnOutlineThatTouchesItselfMakesNoShell) {
  ShellMaker maker(thick(1));
  Shell shell;
  const Corner corner_on_a_later_edge[] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {2, 0, 0}, {0, 4, 0}};
  const Corner corner_on_an_earlier_edge[] = {{0, 4, 0}, {2, 0, 0}, {4, 4, 0}, {4, 0, 0}, {0, 0, 0}};
  const Corner first_corner_on_an_edge[] = {{2, 0, 0}, {4, 4, 0}, {4, 0, 0}, {0, 0, 0}, {0, 4, 0}};
  const Corner edges_along_each_other[] = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {3, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  for (const auto& [outline, size] : {std::pair{corner_on_a_later_edge, 5}, std::pair{corner_on_an_earlier_edge, 5},
                                      std::pair{first_corner_on_an_edge, 5}, std::pair{edges_along_each_other, 6}}) {
    EXPECT_EQ(maker.make(outline, size, true, shell), ShellMade::degenerate) << "the outline of " << size << " corners";
    std::vector<Corner> reversed(outline, outline + size);
    std::reverse(reversed.begin(), reversed.end());
    EXPECT_EQ(maker.make(reversed.data(), size, true, shell), ShellMade::degenerate) << "reversed";
  }
  // A corner on another edge's line but beyond its end, (6, 0) past (4, 0): a face like any other.
  const Corner beside[] = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {6, 0, 0}, {6, 5, 0}, {0, 5, 0}};
  EXPECT_EQ(maker.make(beside, 6, true, shell), ShellMade::solid);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
}

// Below the base, the shell reaches up to it, its top facing down; the face's winding seen from
// above is reversed for it, whichever way it ran.
TEST(Shells, UnderABaseEachShellReachesStraightUpToThePlaneItsTopFacingDown) {
  SolidSettings s;
  s.base = 1.0f;
  ShellMaker maker(s);
  Shell shell;
  const Corner counter_clockwise[] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  const Corner clockwise[] = {{0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 0, 0}};
  for (const Corner* square : {counter_clockwise, clockwise}) {
    ASSERT_EQ(maker.make(square, 4, true, shell), ShellMade::solid);
    EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
    EXPECT_DOUBLE_EQ(shell_volume(shell), 4.0);
    for (const auto& t : triangles_of(shell)) {
      if (t[0][2] == 0 && t[1][2] == 0 && t[2][2] == 0) {
        EXPECT_LT(triangle_normal(t[0], t[1], t[2])[2], 0);
      }
    }
  }
}

// Far from the origin a float32 has no room for a narrow frame: its opening would round onto the
// outline, and the face is written whole instead.
TEST(Shells, AFrameThatRoundsAwayInFloat32IsWrittenWhole) {
  SolidSettings s = thick(1);
  s.frame = 0.001f;
  ShellMaker maker(s);
  Shell shell;
  const float x = 1e7f, y = 1e7f;  // float32's step is 1 there
  const Corner far[] = {{x, y, 0}, {x + 8, y, 0}, {x + 8, y + 8, 0}, {x, y + 8, 0}};
  EXPECT_EQ(maker.make(far, 4, true, shell), ShellMade::frame_whole);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
  EXPECT_EQ(shell_volume(Shell{}), 0.0);
}

TEST(Shells, AFaceTwistedOutOfItsPlaneIsTriangulatedInPlan) {
  // Generation 4 of Subdivision 43: a quad whose shift crosses it over seen along its normal.
  const Corner twisted[] = {{-0.234052032f, -0.5f, 0.154476553f},
                            {-0.259865522f, -0.487657994f, 0.216855943f},
                            {-0.272075355f, -0.487900019f, 0.204619169f},
                            {-0.246640861f, -0.5f, 0.199397102f}};
  ShellMaker maker(thick(0.01f));
  Shell shell;
  ASSERT_EQ(maker.make(twisted, 4, true, shell), ShellMade::solid);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
}

TEST(Shells, OnABaseEachShellReachesStraightDownToThePlane) {
  // A sloping triangle over the base z = -1, wound clockwise seen from above: reordered so that
  // its top faces up.
  const Corner sloping[] = {{0, 0, 1}, {0, 3, 2}, {3, 0, 0}};
  SolidSettings s;
  s.base = -1.0f;
  ShellMaker maker(s);
  Shell shell;
  ASSERT_EQ(maker.make(sloping, 3, true, shell), ShellMade::solid);
  EXPECT_TRUE(closed_and_oriented(triangles_of(shell)));
  // A prism under a plane: its plan's area times its mean height over the base.
  EXPECT_NEAR(shell_volume(shell), 4.5 * (2.0 + 3.0 + 1.0) / 3, 1e-12);
  for (int i = 3; i < 6; ++i) EXPECT_EQ(shell.vertices[i][2], -1.0f);
  const Corner crossing[] = {{0, 0, -2}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(maker.make(crossing, 3, true, shell), ShellMade::degenerate);
  const Corner upright[] = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}};
  EXPECT_EQ(maker.make(upright, 3, true, shell), ShellMade::degenerate);
}

// ---- Files -----------------------------------------------------------------------------------

class SolidFiles : public testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }
  // The run's file, its bytes, and the writer's report.
  std::string write(const std::string& name, const SolidSettings& solid, int threads = 2, int units_per_task = 1,
                    int generation = 5, SolidReport* report = nullptr) {
    const Compilation<Program> compiled = compile_file(test::source_path("rules/q12_t9_p2_o10.rules"));
    RunSettings settings;
    settings.generations = generation;
    settings.threads = threads;
    settings.units_per_task = units_per_task;
    Plan plan = anygeo::plan(*compiled.value, settings);
    WriterSettings writer_settings = output_settings(plan);
    writer_settings.solid = solid;
    Writer writer(path(name), plan, writer_settings);
    execute(plan, {&writer.sink()});
    writer.commit();
    if (report) *report = *writer.solid_report();
    return test::read_text(path(name));
  }
  test::TempDir dir_{"solids"};
};

std::vector<std::array<Corner, 3>> read_binary_stl(const std::string& bytes, std::uint32_t& count) {
  std::memcpy(&count, bytes.data() + 80, 4);
  std::vector<std::array<Corner, 3>> triangles(count);
  for (std::uint32_t t = 0; t < count; ++t)
    for (int v = 0; v < 3; ++v) std::memcpy(triangles[t][v].data(), bytes.data() + 84 + 50 * t + 12 + 12 * v, 12);
  return triangles;
}

TEST_F(SolidFiles, ABinaryStlCountsItsTrianglesAndEveryShellIsClosed) {
  SolidReport report;
  const std::string bytes = write("g5.stl", thick(0.05f), 2, 1, 5, &report);
  std::uint32_t count = 0;
  const auto triangles = read_binary_stl(bytes, count);
  EXPECT_EQ(bytes.size(), 84 + 50 * std::size_t{count});
  EXPECT_EQ(count, report.triangles);
  EXPECT_EQ(report.shells + report.degenerate, 5752u);  // generation 5's faces
  EXPECT_TRUE(closed_and_oriented(triangles));
  EXPECT_FALSE(bytes.starts_with("solid"));  // which readers take for ASCII
  EXPECT_GT(report.volume, 0);
}

TEST_F(SolidFiles, AnAsciiStlHoldsTheSameFacetsAsTheBinary) {
  SolidSettings ascii = thick(0.05f);
  ascii.ascii_stl = true;
  std::uint32_t count = 0;
  const auto binary = read_binary_stl(write("g5.stl", thick(0.05f)), count);
  const std::string text = write("g5.ascii.stl", ascii);
  EXPECT_TRUE(text.starts_with("solid anygeo "));
  std::vector<std::array<Corner, 3>> read;
  std::istringstream in(text);
  std::string word;
  std::array<Corner, 3> facet{};
  int corner = 0;
  while (in >> word)
    if (word == "vertex") {
      Corner& c = facet[corner++];
      in >> c[0] >> c[1] >> c[2];
      if (corner == 3) {
        read.push_back(facet);
        corner = 0;
      }
    }
  EXPECT_EQ(read, binary);  // the shortest text reads back to the same float32
}

TEST_F(SolidFiles, StlAnd3mfAreTheSameBytesForEveryThreadCountAndTaskSize) {
  SolidSettings framed = thick(0.05f);
  framed.frame = 0.01f;
  for (const std::string ext : {".stl", ".3mf"}) {
    const std::string one = write("one" + ext, framed, 1, 1);
    EXPECT_EQ(write("two" + ext, framed, 2, 1), one) << ext;
    EXPECT_EQ(write("seven" + ext, framed, 2, 7), one) << ext;
  }
}

TEST_F(SolidFiles, A3mfModelHasItsUnitsMaterialsObjectsAndABuildItem) {
  SolidSettings cm = thick(0.05f);
  cm.units = Units::cm;
  write("g4.3mf", cm, 2, 1, 4);
  std::string model;
  ASSERT_EQ(test::run_command("unzip -p " + path("g4.3mf") + " 3D/3dmodel.model", model), 0);
  EXPECT_NE(model.find("<model unit=\"centimeter\""), std::string::npos);
  EXPECT_NE(model.find("<base name=\"Q12\""), std::string::npos);  // by the rule that made the faces
  const auto count = [&](const std::string& what) {
    const std::regex pattern(what);
    return std::distance(std::sregex_iterator(model.begin(), model.end(), pattern), std::sregex_iterator());
  };
  EXPECT_EQ(count("<item objectid="), 1);  // a rule file is one part
  EXPECT_EQ(count("<component objectid="), count("<mesh>"));
  std::string listing;
  ASSERT_EQ(test::run_command("unzip -l " + path("g4.3mf"), listing), 0);
  for (const char* member : {"[Content_Types].xml", "_rels/.rels", "3D/3dmodel.model"})
    EXPECT_NE(listing.find(member), std::string::npos) << member;
}

// ---- The command line ------------------------------------------------------------------------

TEST_F(SolidFiles, BadSolidSettingsAreRefusedBeforeAnyFileIsWritten) {
  const std::string rules = test::source_path("rules/q12_t9_p2_o10.rules") + " -g 3 -o ";
  const std::pair<std::string, std::string> refused[] = {
      {"x.stl", "STL and 3MF hold solids"},
      {"x.stl --solid 0", "the thickness must be a number more than 0, got 0"},
      {"x.stl --solid -1", "the thickness must be a number more than 0, got -1"},
      {"x.3mf --solid nan", "the thickness must be a number more than 0"},
      {"x.stl --solid 1 --frame-width 0", "the frame width must be a number more than 0"},
      {"x.stl --solid 1 --scale -2", "the scale must be a number more than 0"},
      {"x.stl --solid 1 --base 0", "give one"},
      {"x.obj --solid 1", "which an .stl or a .3mf (-o) holds"},
      {"x.3mf --solid 1 --ascii-stl", "--ascii-stl is for an .stl"},
      {"x.obj --frame-width 1", "shape solids"},
  };
  for (const auto& [arguments, message] : refused) {
    std::string output;
    EXPECT_NE(test::run_command(std::string(ANYGEO_RUN) + " " + rules + path(arguments), output), 0) << arguments;
    EXPECT_NE(output.find(message), std::string::npos) << arguments << "\n" << output;
    EXPECT_TRUE(fs::is_empty(dir_.path(""))) << arguments;
  }
}

// A face that is a line makes no shell: no file at all is better than one a slicer refuses.
TEST_F(SolidFiles, AnOutputOfNoShellIsOneErrorAndNoFileInEitherFormat) {
  const std::string rules = path("line.rules");
  std::ofstream(rules) << "start { face (0, 0, 0) (1, 0, 0) (2, 0, 0) }\nrule T <A B C> { face A B C }\n";
  for (const std::string target : {"line.stl", "line.3mf", "line.stl --ascii-stl"}) {
    std::string output;
    EXPECT_EQ(test::run_command(fmt::format("{} {} -g 1 --solid 0.1 -o {}", ANYGEO_RUN, rules, path(target)), output),
              1)
        << target;
    EXPECT_NE(output.find(path(target.substr(0, 8)) + ": no face of the output makes a shell, so there is nothing to "
                                                      "print"),
              std::string::npos)
        << output;
    EXPECT_NE(output.find("warning: 1 faces were left out"), std::string::npos) << output;
    EXPECT_FALSE(fs::exists(path(target.substr(0, 8)))) << target;
  }
}

// With materials, a 3MF's base materials are the program's, and a shell of another material than
// its object's first is painted with its own; in metres, as a building's model is drawn.
TEST_F(SolidFiles, A3mfOfAProgramWithMaterialsPaintsEachShellWithItsMaterial) {
  std::string output;
  ASSERT_EQ(test::run_command(fmt::format("{} {} -g 3 --solid 0.02 --units m -o {}", ANYGEO_RUN,
                                          test::source_path("examples/choices/framed_centre.rules"), path("m.3mf")),
                              output),
            0)
      << output;
  std::string model;
  ASSERT_EQ(test::run_command("unzip -p " + path("m.3mf") + " 3D/3dmodel.model", model), 0);
  EXPECT_NE(model.find("<model unit=\"meter\""), std::string::npos);
  EXPECT_NE(model.find("<basematerials id=\"1\">\n<base name=\"no material\" displaycolor=\"#BAB0ACFF\"/>\n"
                       "<base name=\"bronze\" displaycolor=\"#4E79A7FF\"/>\n"
                       "<base name=\"glass\" displaycolor=\"#F28E2BFF\"/>\n</basematerials>"),
            std::string::npos)
      << model.substr(0, 800);
  EXPECT_EQ(model.find("<base name=\"Q"), std::string::npos);  // no rule's name: the materials colour it
  const std::regex painted("<triangle v1=\"\\d+\" v2=\"\\d+\" v3=\"\\d+\" p1=\"(\\d)\"/>");
  std::set<std::string> paints;
  for (auto m = std::sregex_iterator(model.begin(), model.end(), painted); m != std::sregex_iterator(); ++m)
    paints.insert((*m)[1]);
  EXPECT_EQ(paints, (std::set<std::string>{"2"})) << "glass shells in objects that start in bronze";
}

// A binary STL whose header began "solid" would be read as ASCII by many readers.
TEST_F(SolidFiles, ABinaryStlsHeaderNeverBeginsWithSolid) {
  const Compilation<Program> compiled = compile_file(test::source_path("rules/q12_t9_p2_o10.rules"));
  RunSettings settings;
  settings.generations = 2;
  Plan plan = anygeo::plan(*compiled.value, settings);
  WriterSettings writer_settings = output_settings(plan);
  writer_settings.comment = "solid ground\nfloor";
  writer_settings.solid = thick(0.01f);
  Writer writer(path("s.stl"), plan, writer_settings);
  execute(plan, {&writer.sink()});
  writer.commit();
  const std::string bytes = test::read_text(path("s.stl"));
  EXPECT_EQ(bytes.substr(0, 20), "# solid ground floor");
  EXPECT_EQ(bytes.substr(20, 60), std::string(60, ' '));
}

TEST_F(SolidFiles, AFrameWiderThanEveryFaceAndATinyScaleAreCountedWarnings) {
  std::string output;
  const std::string command = std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") +
                              " -g 3 --solid 0.01 --frame-width 5 -o " + path("x.stl");
  ASSERT_EQ(test::run_command(command, output), 0) << output;
  EXPECT_NE(output.find("warning: 172 of 172 shells were written whole, not framed"), std::string::npos) << output;
  EXPECT_NE(output.find("warning: 172 of 172 shells have a wall, frame, opening or face narrower than the minimum "
                        "feature, 0.4 mm"),
            std::string::npos)
      << output;
}

}  // namespace
}  // namespace anygeo
