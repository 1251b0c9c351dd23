// Facades and input meshes: panels placed by symmetry operations, facades summed from panels,
// meshes of every kind as the start, and bad facade and mesh files.
#include <gtest/gtest.h>

#include <map>

#include <bit>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "runtime/face_counts.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

std::string run(const std::string& arguments, int& status) {
  std::string output;
  status = test::run_command(std::string(ANYGEO_RUN) + " " + arguments, output);
  return output;
}

float as_float(std::uint32_t bits) { return std::bit_cast<float>(bits); }
std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// A face record with every corner moved by `move` and, for reflections, the corners after the first reversed.
test::FaceRecord transformed(const test::FaceRecord& face, std::array<float, 3> (*move)(std::array<float, 3>),
                             bool reverse) {
  const std::uint32_t size = face[0];
  test::FaceRecord out{size};
  out.resize(1 + size * 3);
  for (std::uint32_t c = 0; c < size; ++c) {
    const auto p = move({as_float(face[1 + c * 3]), as_float(face[2 + c * 3]), as_float(face[3 + c * 3])});
    const std::uint32_t to = reverse && c > 0 ? size - c : c;
    for (int k = 0; k < 3; ++k) out[1 + to * 3 + k] = bits(p[k]);
  }
  return out;
}

class Panel : public testing::Test {
 protected:
  // A unit panel centred on the origin: scaling by 1 and moving by 0 change no bit.
  std::vector<test::FaceRecord> placed(char mirror, int rotate) {
    return test::run_placed(sub_, 4, {panel_placement(-0.5, -0.5, 1, 1, mirror, rotate)});
  }
  Subdivision sub_ = test::compile_file("rules/q12_t9_p2_o10.rules");
};

TEST_F(Panel, AnUnrotatedUnitPanelIsTheSeedsArithmeticUntouched) {
  EXPECT_EQ(placed(0, 0), test::run_generation(sub_, 4));
}

TEST_F(Panel, AMirroredPanelIsTheOriginalReflectedBitForBitWithItsFacesStillCounterClockwise) {
  std::vector<test::FaceRecord> expected;
  for (const auto& f : test::run_generation(sub_, 4))
    expected.push_back(transformed(
        f,
        [](std::array<float, 3> p) {
          return std::array<float, 3>{-p[0], p[1], p[2]};
        },
        true));
  EXPECT_EQ(test::sorted(placed('x', 0)), test::sorted(expected));
}

TEST_F(Panel, APanelTurnedAQuarterIsTheOriginalTurnedBitForBit) {
  std::vector<test::FaceRecord> expected;
  for (const auto& f : test::run_generation(sub_, 4))
    expected.push_back(transformed(
        f,
        [](std::array<float, 3> p) {
          return std::array<float, 3>{-p[1], p[0], p[2]};
        },
        false));
  EXPECT_EQ(test::sorted(placed(0, 90)), test::sorted(expected));
}

TEST_F(Panel, ThePanelNextAlongTheGridIsItsNeighbourTranslatedByTheBay) {
  // Translation is not exact in float32 (x + 0.5 and x + 3.5 round apart), so within a rounding.
  const auto here = test::run_placed(sub_, 4, {panel_placement(0, 0, 3, 2, 0, 0)});
  const auto next = test::run_placed(sub_, 4, {panel_placement(3, 0, 3, 2, 0, 0)});
  ASSERT_EQ(here.size(), next.size());
  for (std::size_t f = 0; f < here.size(); ++f)
    for (std::uint32_t c = 0; c < here[f][0]; ++c) {
      EXPECT_NEAR(as_float(next[f][1 + c * 3]), as_float(here[f][1 + c * 3]) + 3, 1e-6);
      EXPECT_EQ(next[f][2 + c * 3], here[f][2 + c * 3]);
      EXPECT_EQ(next[f][3 + c * 3], here[f][3 + c * 3]);
    }
}

TEST_F(Panel, MirroringTwiceByRotatingHalfATurnAndMirroringInYIsMirroringInX) {
  EXPECT_EQ(test::sorted(placed('y', 180)), test::sorted(placed('x', 0)));
}

class Facade : public testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_.path(name)) << text;
    return dir_.path(name);
  }
  static std::string rules(const std::string& name) { return test::source_path("rules/" + name + ".rules"); }
  static std::uint64_t faces_in_obj(const std::string& path) {
    std::istringstream obj(test::read_text(path));
    std::uint64_t faces = 0;
    for (std::string line; std::getline(obj, line);) faces += line.starts_with("f ");
    return faces;
  }
  static std::uint64_t predicted(const std::string& name, int generation) {
    return static_cast<std::uint64_t>(
        predict_counts(test::compile_file("rules/" + name + ".rules"), generation, Unmatched::keep).back().faces);
  }
  test::TempDir dir_{"facade"};
};

TEST_F(Facade, ItsFaceCountIsTheSumOfItsPanels) {
  const std::string file = write("three.facade",
                                 "columns 3 of 2\nrows (1, 1.5)\n"
                                 "panel all use \"" +
                                     rules("q12_t9_p2_o10") +
                                     "\" generation 3\n"
                                     "panel columns 2 use \"" +
                                     rules("t2") +
                                     "\" generation 2 + row\n"
                                     "panel columns 3 rows 2 use \"" +
                                     rules("q9") + "\" generation 2 mirror y\n");
  int status;
  const std::string out = run(file + " -o " + dir_.path("three.obj"), status);
  ASSERT_EQ(status, 0) << out;
  const std::uint64_t expected =
      3 * predicted("q12_t9_p2_o10", 3) + predicted("t2", 3) + predicted("t2", 4) + predicted("q9", 2);
  EXPECT_EQ(faces_in_obj(dir_.path("three.obj")), expected);
  EXPECT_NE(out.find("facade: 6 panels of 3 subdivisions, " + std::to_string(expected) + " faces"), std::string::npos)
      << out;
}

TEST_F(Facade, APanelArgumentVariesAcrossColumnsAndEachValueIsCompiledOnce) {
  const std::string file = write("gradient.facade",
                                 "columns 4 of 1\nrows 1 of 1\n"
                                 "panel all use \"" +
                                     rules("lib/q10") + "\" (u = 0.2 + column / 10) generation 2\n");
  int status;
  const std::string out = run(file + " -o " + dir_.path("gradient.obj"), status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("facade: 4 panels of 4 subdivisions, 64 faces"), std::string::npos) << out;
  EXPECT_NE(test::read_text(dir_.path("gradient.obj")).find("g g2_q10(u=0.3).Q10"), std::string::npos);
}

TEST_F(Facade, AMeshsFacesArePanelsEachInItsOwnFrame) {
  std::ofstream(dir_.path("cube.obj")) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                          "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const std::string file = write("cube.facade",
                                 "mesh \"cube.obj\"\n"
                                 "panel all use \"" +
                                     rules("q12_t9_p2_o10") +
                                     "\" generation 2\n"
                                     "panel faces 2 generation 3\n"
                                     "panel faces 3..6 every 2 use \"" +
                                     rules("q9") + "\" generation 1\n");
  int status;
  const std::string out = run(file + " -o " + dir_.path("cube.obj.obj"), status);
  ASSERT_EQ(status, 0) << out;
  // Faces 1, 4, 6: subdivision 43 in generation 2; face 2 in generation 3; faces 3 and 5: Q9 once.
  const std::uint64_t expected = 3 * predicted("q12_t9_p2_o10", 2) + predicted("q12_t9_p2_o10", 3) + 2 * 9;
  EXPECT_EQ(faces_in_obj(dir_.path("cube.obj.obj")), expected);
}

TEST_F(Facade, PanelsOfOneRuleFileDrawTheirOwnChancesAndTheSeedReproducesThem) {
  const std::string weathered = test::source_path("examples/choices/weathered.rules");
  const std::string file =
      write("chance.facade", "columns 2 of 1\nrows 1 of 1\npanel all use \"" + weathered + "\" generation 4\n");
  int status;
  const auto obj_of_seed = [&](const std::string& seed) {
    const std::string obj = dir_.path("chance" + seed + ".obj");
    EXPECT_EQ((run(file + " --seed " + seed + " -o " + obj, status), status), 0);
    return test::read_text(obj);
  };
  // The panels lie side by side, x in [0, 1] and [1, 2]: each panel's face centres, in its own frame.
  const auto panels = [](const std::string& obj) {
    std::istringstream text(obj);
    std::vector<std::array<float, 2>> vertices(1);
    std::array<std::multiset<std::pair<long, long>>, 2> centres;
    for (std::string line; std::getline(text, line);) {
      std::istringstream words(line);
      std::string kind;
      words >> kind;
      if (kind == "v") {
        auto& v = vertices.emplace_back();
        words >> v[0] >> v[1];
      }
      if (kind != "f") continue;
      float x = 0, y = 0;
      int corners = 0;
      for (std::string corner; words >> corner; ++corners) {
        x += vertices[std::stoul(corner)][0];
        y += vertices[std::stoul(corner)][1];
      }
      x /= static_cast<float>(corners);
      y /= static_cast<float>(corners);
      const int panel = x < 1 ? 0 : 1;
      centres[panel].emplace(std::lround((x - static_cast<float>(panel)) * 1e4f), std::lround(y * 1e4f));
    }
    return centres;
  };
  const std::string seed_0 = obj_of_seed("0");
  const auto centres = panels(seed_0);
  ASSERT_FALSE(centres[0].empty());
  EXPECT_NE(centres[0], centres[1]) << "the two panels are copies";
  EXPECT_EQ(obj_of_seed("0"), seed_0);
  EXPECT_NE(obj_of_seed("1"), seed_0);
}

TEST_F(Facade, ItsFilesAreByteForByteTheSameOnOneThreadAndOnTwo) {
  const std::string facade = test::source_path("examples/crown-hall/prototype-1.facade");
  int status;
  for (const char* threads : {"1", "2"})
    for (const char* format : {"obj", "dxf"})
      ASSERT_EQ((run(facade + " -j " + threads + " -o " + dir_.path(std::string("p5-") + threads + "." + format),
                     status),
                 status),
                0);
  EXPECT_EQ(test::read_text(dir_.path("p5-1.obj")), test::read_text(dir_.path("p5-2.obj")));
  EXPECT_EQ(test::read_text(dir_.path("p5-1.dxf")), test::read_text(dir_.path("p5-2.dxf")));
}

// A facade's file labels every face with its deepest panel's generation, but each face still says
// its panel's own, which colouring by generation shows.
TEST_F(Facade, EachFaceSaysItsPanelsOwnGeneration) {
  const Compilation<anygeo::Facade> facade =
      compile_facade_text("two.facade", "columns 3 of 1\nrows 1 of 1\npanel all use \"" + rules("q12_t9_p2_o10") +
                                            "\" generation 2\npanel columns 2 use \"" + rules("t2") +
                                            "\" generation 4\n");
  ASSERT_TRUE(facade.value) << facade.text;
  test::CollectSink sink(4);
  RunSettings settings;
  settings.measure = false;
  run(*facade.value, settings, &sink);
  std::map<std::uint32_t, std::uint64_t> by_generation;
  for (const auto& face : sink.faces) ++by_generation[face.generation_made];
  EXPECT_EQ(by_generation,
            (std::map<std::uint32_t, std::uint64_t>{{2, 2 * predicted("q12_t9_p2_o10", 2)}, {4, predicted("t2", 4)}}));
}

TEST_F(Facade, EveryCrownHallPrototypeBuildsFromItsExampleFile) {
  for (const char* name : {"framework", "prototype-1", "prototype-2", "prototype-3", "prototype-4", "prototype-5"}) {
    SCOPED_TRACE(name);
    int status;
    const std::string out = run(test::source_path(std::string("examples/crown-hall/") + name + ".facade"), status);
    EXPECT_EQ(status, 0) << out;
    EXPECT_NE(out.find("facade: 44 panels"), std::string::npos) << out;
  }
  int status;
  const std::string out = run(test::source_path("examples/crown-hall/building.facade"), status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("facade: 136 panels of 2 subdivisions, 273512 faces"), std::string::npos) << out;
}

class StartMesh : public testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_.path(name), std::ios::binary) << text;
    return dir_.path(name);
  }
  static std::string rules() { return test::source_path("rules/q12_t9_p2_o10.rules"); }
  // Every vertex of an OBJ, as written.
  static std::vector<std::array<double, 3>> vertices(const std::string& path) {
    std::istringstream obj(test::read_text(path));
    std::vector<std::array<double, 3>> out;
    for (std::string line; std::getline(obj, line);)
      if (line.starts_with("v ")) {
        std::istringstream v(line.substr(2));
        std::array<double, 3> p;
        v >> p[0] >> p[1] >> p[2];
        out.push_back(p);
      }
    return out;
  }
  test::TempDir dir_{"start-mesh"};
};

constexpr const char* kCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

TEST_F(StartMesh, TrianglesQuadsAndNGonsAreEachSubdividedByTheRuleForTheirSize) {
  const std::string mesh = write("mixed.obj",
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 1 0\nv 2.5 2 0\n"
                                 "v 1.5 2 0\nv 4 0 0\nv 5 0 0\nv 5.5 1 0\nv 5 2 0\nv 4 2 0\nv 3.5 1 0\n"
                                 "f 1 2 3\nf 1 2 3 4\nf 5 6 7 8 2/1/1\nf -6 -5 -4 -3 -2 -1\n");
  int status;
  const std::string out = run(rules() + " --start " + mesh + " -g 3 --stats", status);
  ASSERT_EQ(status, 0) << out;
  // Generation 3 from a triangle (T9), a quad (Q12), a pentagon (P2); the hexagon has no rule and stays.
  Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  std::uint64_t expected = 1;
  for (const Face& face : {Face(3), Face(4), Face(5)}) {
    s.start = {face};
    expected += static_cast<std::uint64_t>(predict_counts(s, 3, Unmatched::keep).back().faces);
  }
  EXPECT_NE(out.find("generation 3: " + std::to_string(expected) + " faces"), std::string::npos) << out;
}

TEST_F(StartMesh, TheReliefOfACubeGoesOutwardOnEverySide) {
  const std::string mesh = write("cube.obj", kCube);
  int status;
  const std::string out = run(rules() + " --start " + mesh + " -g 3 -o " + dir_.path("cube-g3.obj"), status);
  ASSERT_EQ(status, 0) << out;
  const auto points = vertices(dir_.path("cube-g3.obj"));
  ASSERT_GT(points.size(), 1000u);
  for (const auto& p : points) {
    const double outward = std::max({std::abs(p[0] - 0.5), std::abs(p[1] - 0.5), std::abs(p[2] - 0.5)});
    ASSERT_GE(outward, 0.5 - 1e-6) << p[0] << " " << p[1] << " " << p[2];
  }
}

TEST_F(StartMesh, TheSeedsQuadInItsOwnFrameIsTheSeedBitForBit) {
  const std::string mesh = write("quad.obj", "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nf 1 2 3 4\n");
  int status;
  ASSERT_EQ((run(rules() + " -g 4 -o " + dir_.path("plain.obj"), status), status), 0);
  ASSERT_EQ((run(rules() + " --start " + mesh + " -g 4 -o " + dir_.path("framed.obj"), status), status), 0);
  EXPECT_EQ(test::read_text(dir_.path("plain.obj")), test::read_text(dir_.path("framed.obj")));
}

TEST_F(StartMesh, ReliefGoesAlongAnyDirectionAsked) {
  // A wall standing in the xz plane, with the relief asked toward -y (out of the wall's front).
  const std::string mesh = write("wall.obj", "v -0.5 0 0\nv 0.5 0 0\nv 0.5 0 1\nv -0.5 0 1\nf 1 2 3 4\n");
  int status;
  const std::string out =
      run(rules() + " --start " + mesh + " --frame 0,-1,0 -g 3 -o " + dir_.path("wall.obj"), status);
  ASSERT_EQ(status, 0) << out;
  double deepest = 0;
  for (const auto& p : vertices(dir_.path("wall.obj"))) {
    ASSERT_LE(p[1], 1e-6);
    deepest = std::min(deepest, p[1]);
  }
  EXPECT_LT(deepest, -0.01);
  // Along z, the direction of the seed, nothing moves at all.
  ASSERT_EQ((run(rules() + " -g 4 -o " + dir_.path("plain.obj"), status), status), 0);
  ASSERT_EQ((run(rules() + " --frame 0,0,1 -g 4 -o " + dir_.path("along-z.obj"), status), status), 0);
  EXPECT_EQ(test::read_text(dir_.path("plain.obj")), test::read_text(dir_.path("along-z.obj")));
}

TEST_F(StartMesh, ANonPlanarQuadKeepsItsCorners) {
  const std::string mesh = write("bent.obj", "v 0 0 0\nv 2 0 0.3\nv 2 2 0\nv 0 2 0.5\nf 1 2 3 4\n");
  int status;
  const std::string out = run(rules() + " --start " + mesh + " -g 1 -o " + dir_.path("bent-g1.obj"), status);
  ASSERT_EQ(status, 0) << out;
  const auto points = vertices(dir_.path("bent-g1.obj"));
  for (const std::array<double, 3> corner : {std::array<double, 3>{0, 0, 0}, {2, 0, 0.3}, {2, 2, 0}, {0, 2, 0.5}}) {
    double nearest = 1e9;
    for (const auto& p : points)
      nearest = std::min(nearest, std::hypot(p[0] - corner[0], p[1] - corner[1], p[2] - corner[2]));
    EXPECT_LT(nearest, 1e-5) << corner[0] << " " << corner[1] << " " << corner[2];
  }
}

TEST_F(StartMesh, AsciiAndBinaryPlyGiveWhatTheSameObjGives) {
  const std::string obj = write("cube.obj", kCube);
  std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
      "property double z\nelement face 6\nproperty list uchar uint vertex_indices\nend_header\n";
  const int corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& c : corners) {
    ascii += fmt::format("{} {} {}\n", c[0], c[1], c[2]);
    for (int k = 0; k < 3; ++k) {
      const double v = c[k];
      binary.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  for (const auto& f : faces) {
    ascii += fmt::format("4 {} {} {} {}\n", f[0], f[1], f[2], f[3]);
    binary += '\4';
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t i = static_cast<std::uint32_t>(f[k]);
      binary.append(reinterpret_cast<const char*>(&i), sizeof i);
    }
  }
  const std::string a = write("cube-ascii.ply", ascii), b = write("cube-binary.ply", binary);
  int status;
  for (const auto& [mesh, out] : {std::pair{obj, "from-obj.obj"}, {a, "from-ascii.obj"}, {b, "from-binary.obj"}})
    ASSERT_EQ((run(rules() + " --start " + mesh + " -g 2 -o " + dir_.path(out), status), status), 0);
  const std::string expected = test::read_text(dir_.path("from-obj.obj"));
  EXPECT_EQ(test::read_text(dir_.path("from-ascii.obj")), expected);
  EXPECT_EQ(test::read_text(dir_.path("from-binary.obj")), expected);
}

TEST_F(StartMesh, ABadMeshIsAnErrorNamingTheLineAndNothingIsWritten) {
  const std::string mesh = write("bad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n");
  int status;
  const std::string out = run(rules() + " --start " + mesh + " -g 2 -o " + dir_.path("never.obj"), status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find(mesh + ":4: a face refers to vertex 9, but there are 3 before it"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir_.path("never.obj")));
}

}  // namespace
}  // namespace anygeo
