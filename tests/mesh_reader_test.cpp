// Meshes read a piece at a time: larger than any rule file, the same faces from OBJ and PLY across
// the pieces' borders, and a located error, not a crash or a file read forever, past their limits.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <vector>

#include "io/mesh_reader.hpp"
#include "program/source.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// A wall of n x n vertices in quads, its coordinates written with six decimals as exporters do.
struct Grid {
  int n;
  std::string coordinates(int i, int j) const {
    return fmt::format("{:.6f} {:.6f} {:.6f}", i * 0.123457, j * 0.234567, ((i * 7 + j * 13) % 97) * 0.001031);
  }
  // As the reader makes them: the text read as a double, then rounded to float32.
  std::array<float, 3> vertex(int i, int j) const {
    std::istringstream in(coordinates(i, j));
    double x, y, z;
    in >> x >> y >> z;
    return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
  }
  int index(int i, int j) const { return j * n + i; }
  std::array<int, 4> quad(int i, int j) const {
    return {index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)};
  }
};

void write_obj(const Grid& g, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  out << "# a generated wall\no wall\n";
  fmt::memory_buffer text;
  for (int j = 0; j < g.n; ++j) {
    for (int i = 0; i < g.n; ++i) fmt::format_to(std::back_inserter(text), "v {}\n", g.coordinates(i, j));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    text.clear();
  }
  out << "vt 0 0\nvn 0 0 1\n";
  for (int j = 0; j + 1 < g.n; ++j) {
    for (int i = 0; i + 1 < g.n; ++i) {
      const auto q = g.quad(i, j);
      fmt::format_to(std::back_inserter(text), "f {}/1/1 {}/1/1 {}/1/1 {}/1/1\n", q[0] + 1, q[1] + 1, q[2] + 1,
                     q[3] + 1);
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    text.clear();
  }
}

void write_ply(const Grid& g, const std::string& path, bool ascii) {
  std::ofstream out(path, std::ios::binary);
  out << fmt::format(
      "ply\nformat {} 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n"
      "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
      ascii ? "ascii" : "binary_little_endian", g.n * g.n, (g.n - 1) * (g.n - 1));
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      const auto v = g.vertex(i, j);
      if (ascii)
        out << fmt::format("{} {} {}\n", v[0], v[1], v[2]);
      else
        out.write(reinterpret_cast<const char*>(v.data()), sizeof v);
    }
  for (int j = 0; j + 1 < g.n; ++j)
    for (int i = 0; i + 1 < g.n; ++i) {
      const auto q = g.quad(i, j);
      if (ascii) {
        out << fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
      } else {
        out.put(4);
        out.write(reinterpret_cast<const char*>(q.data()), sizeof q);
      }
    }
}

void expect_grid(const std::vector<Face>& faces, const Grid& g) {
  ASSERT_EQ(faces.size(), static_cast<std::size_t>((g.n - 1) * (g.n - 1)));
  for (const auto& [i, j] : {std::pair{0, 0}, {g.n / 2, g.n / 3}, {g.n - 2, g.n - 2}}) {
    const Face& face = faces[static_cast<std::size_t>(j * (g.n - 1) + i)];
    ASSERT_EQ(face.size(), 4u);
    EXPECT_EQ(face[0], g.vertex(i, j));
    EXPECT_EQ(face[1], g.vertex(i + 1, j));
    EXPECT_EQ(face[2], g.vertex(i + 1, j + 1));
    EXPECT_EQ(face[3], g.vertex(i, j + 1));
  }
}

std::string error_of(const std::string& path, const MeshLimits& limits = {}) {
  try {
    read_mesh_within(path, limits);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

class MeshReader : public testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  std::string path(const std::string& name) const { return dir_.path(name); }
  test::TempDir dir_{"mesh-reader"};
};

TEST_F(MeshReader, AnObjLargerThanARuleFileMayBeLoads) {
  const Grid grid{950};  // 71 MB
  write_obj(grid, path("wall.obj"));
  ASSERT_GT(fs::file_size(path("wall.obj")), kMaxSourceBytes);
  expect_grid(read_mesh(path("wall.obj")), grid);
}

TEST_F(MeshReader, ObjAsciiPlyAndBinaryPlyGiveTheSameFacesAcrossManyPieces) {
  const Grid grid{400};  // 4 to 8 MB each
  write_obj(grid, path("wall.obj"));
  write_ply(grid, path("ascii.ply"), true);
  write_ply(grid, path("binary.ply"), false);
  const std::vector<Face> obj = read_mesh(path("wall.obj"));
  expect_grid(obj, grid);
  EXPECT_EQ(read_mesh(path("ascii.ply")), obj);
  EXPECT_EQ(read_mesh(path("binary.ply")), obj);
}

TEST_F(MeshReader, AMeshPastALimitIsAnErrorNamingTheLine) {
  const std::string quads = write("quads.obj",
                                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n# a comment\n"
                                  "f 1 2 3 4\nf 1 2 3 4\nf 2 5 3\n");
  MeshLimits limits;
  limits.vertices = 4;
  EXPECT_EQ(error_of(quads, limits), quads + ":5: 5 vertices, more than a mesh may have (4)");
  limits = {};
  limits.corners = 10;
  EXPECT_EQ(error_of(quads, limits),
            quads + ":9: the faces have more than 10 corners in all, more than a mesh may have");
  limits = {};
  limits.line_bytes = 8;
  EXPECT_EQ(error_of(quads, limits), quads + ":6: a line longer than 8 bytes: not a mesh file");
  limits = {};
  limits.bytes = 60;  // the 61st byte is on line 7
  EXPECT_EQ(error_of(quads, limits), quads + ":7: the file is larger than 60 bytes, more than a mesh may be");
  const std::string ply = write("quads.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n");
  limits = {};
  limits.vertices = 4;
  EXPECT_EQ(error_of(ply, limits), ply + ":3: 5 vertices, more than a mesh may have (4)");
}

TEST_F(MeshReader, AFileWithoutLineBreaksIsRefusedAfterItsFirstMegabyte) {
  fs::create_symlink("/dev/zero", path("zero.obj"));
  EXPECT_EQ(error_of(path("zero.obj")), path("zero.obj") + ":1: a line longer than 1 MiB: not a mesh file");
  std::string out;
  EXPECT_EQ(test::run_command(std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") +
                                  " --start " + path("zero.obj") + " -g 1 -o " + path("never.obj"),
                              out),
            1);
  EXPECT_NE(out.find("zero.obj:1: a line longer than 1 MiB: not a mesh file"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("never.obj")));
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

// A PLY header over the given vertex properties, a triangle's face list, and `format`.
std::string ply_header(const std::string& format, const std::string& vertex_type, int vertices, int faces) {
  return fmt::format(
      "ply\nformat {} 1.0\nelement vertex {}\nproperty {} x\nproperty {} y\nproperty {} z\n"
      "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
      format, vertices, vertex_type, vertex_type, vertex_type, faces);
}

template <typename T>
void put(std::string& out, T value, bool big_endian = false) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

// A binary triangle (0,0,0) (1,0,0) (0,1,0) with coordinates of type T.
template <typename T>
std::string binary_triangle(const std::string& type, bool big_endian = false) {
  std::string ply = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian", type, 3, 1);
  for (const auto& v : {std::array<T, 3>{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})
    for (T c : v) put(ply, c, big_endian);
  ply.push_back(3);
  for (std::int32_t i : {0, 1, 2}) put(ply, i, big_endian);
  return ply;
}

const std::vector<Face> kTriangle = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};

TEST_F(MeshReader, BigEndianAndIntegerCoordinatePlysAndAnObjWithoutAFinalNewlineReadAsTheirFaces) {
  EXPECT_EQ(read_mesh(write("big.ply", binary_triangle<float>("float", true))), kTriangle);
  EXPECT_EQ(read_mesh(write("double.ply", binary_triangle<double>("double", true))), kTriangle);
  EXPECT_EQ(read_mesh(write("short.ply", binary_triangle<std::int16_t>("short"))), kTriangle);
  EXPECT_EQ(read_mesh(write("ushort.ply", binary_triangle<std::uint16_t>("ushort"))), kTriangle);
  EXPECT_EQ(read_mesh(write("char.ply", binary_triangle<std::int8_t>("char"))), kTriangle);
  EXPECT_EQ(read_mesh(write("uchar.ply", binary_triangle<std::uint8_t>("uchar"))), kTriangle);
  EXPECT_EQ(read_mesh(write("end.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3")), kTriangle);
}

TEST_F(MeshReader, DamagedObjAndPlyFilesAreErrorsNamingTheLineOrItem) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(error_of(write("two.obj", obj + "f 1 2\n")),
            path("two.obj") + ":4: a face has 2 corners; faces have 3 to 64");
  EXPECT_EQ(error_of(write("flat.obj", "v 1 2\n")), path("flat.obj") + ":1: a vertex needs three coordinates: v X Y Z");
  const std::string ply = binary_triangle<float>("float");
  EXPECT_EQ(error_of(write("short.ply", ply.substr(0, ply.size() - 20))),
            path("short.ply") + ": the body ends before vertex 3 of 3");
  std::string past = ply;
  past[past.size() - 4] = 9;  // the last corner's index, little-endian
  EXPECT_EQ(error_of(write("past.ply", past)), path("past.ply") + ": face 1 of 1 refers to vertex 9, but there are 3");
  std::string ascii = ply_header("ascii", "float", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n";
  ascii.replace(ascii.find("list uchar int"), 14, "list int int");
  EXPECT_EQ(error_of(write("list.ply", ascii)), path("list.ply") + ": face 1 of 1 has a list of -1 items");
  EXPECT_EQ(error_of(write("format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n")),
            path("format.ply") + ":2: unknown PLY format 'binary_middle_endian'");
  EXPECT_EQ(error_of(write("element.ply", "ply\nformat ascii 1.0\nelement vertex\nend_header\n")),
            path("element.ply") + ":3: expected 'element NAME COUNT'");
  EXPECT_EQ(error_of(write("type.ply", ply_header("ascii", "half", 3, 1))),
            path("type.ply") + ":4: unknown property type 'half'");
}

// Each way an OBJ or a PLY can be wrong, as a designer exporting from another tool might meet it:
// the file and, where there is one, the line, then what is wrong in the file's own terms.
TEST_F(MeshReader, EveryWayAMeshFileCanBeWrongIsOneErrorNamingTheFileAndTheLine) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\n";
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  std::filesystem::create_directories(path("folder.obj"));
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"index.obj", obj + "f 1 2 x\n", ":4: 'x' is not a vertex index"},
      {"zero.obj", obj + "f 0 1 2\n", ":4: a face refers to vertex 0, but there are 3 before it"},
      {"one.obj", "v 0 0 0\nf 1 2 3\n", ":2: a face refers to vertex 2, but there is 1 before it"},
      {"behind.obj", obj + "f -4 1 2\n", ":4: a face refers to vertex -4, but there are 3 before it"},
      {"ahead.obj", obj + "f 1 2 4\nv 1 1 0\n", ":4: a face refers to vertex 4, but there are 3 before it"},
      {"huge.obj", "v 1e39 0 0\n", ":1: a vertex coordinate is not a finite float32 number"},
      {"nan.obj", "v 0 nan 0\n", ":1: a vertex coordinate is not a finite float32 number"},
      {"word.obj", "v 0 zero 0\n", ":1: a vertex needs three coordinates: v X Y Z"},
      {"none.obj", "# only a comment\nv 0 0 0\n", ": the mesh has no faces"},
      {"mesh.stl", obj, ": cannot read this mesh: give an .obj or .ply file"},
      {"obj", obj, ": cannot read this mesh: give an .obj or .ply file"},
      {"first.ply", "plx\n", ":1: not a PLY file: the first line must be 'ply'"},
      {"early.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", ":3: a property before any element"},
      {"open.ply", header + xyz, ": the PLY header has no format or no end_header"},
      {"unformatted.ply", "ply\nelement vertex 0\nend_header\n", ": the PLY header has no format or no end_header"},
      {"flat.ply", header + "property float x\nproperty float y\nend_header\n0 0\n1 0\n0 1\n",
       ": the vertices lack an x, y or z property"},
      {"count.ply", "ply\nformat ascii 1.0\nelement vertex many\nend_header\n", ":3: expected 'element NAME COUNT'"},
      {"fraction.ply",
       header + xyz +
           "element face 1\nproperty list uchar double vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
           "3 0 1 1.5\n",
       ": face 1 of 1 refers to vertex 1.5, but there are 3"},
      {"long.ply", header + xyz + face + "end_header\n0 0 0\n1 0 0\n0 1 0\n2000000 0 1 2\n",
       ": face 1 of 1 has a list of 2000000 items"},
      {"short.ply", header + xyz + face + "end_header\n0 0 0\n1 0 0\n0 1\n", ": the body ends before vertex 3 of 3"},
      {"word.ply", header + xyz + face + "end_header\n0 0 0\n1 0 0\n0 1 z\n3 0 1 2\n",
       ": the body ends before vertex 3 of 3"},
      {"infinite.ply", header + xyz + face + "end_header\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n",
       ": a vertex coordinate is not a finite float32 number"},
  };
  for (const auto& [name, text, error] : cases) EXPECT_EQ(error_of(write(name, text)), path(name) + error) << name;
  EXPECT_EQ(error_of(path("folder.obj")), path("folder.obj") + ": cannot read: it is a directory");
  EXPECT_EQ(error_of(path("missing.ply")), path("missing.ply") + ": cannot open: No such file or directory");
}

// What other tools write besides positions and corners, read past or read under its other names.
TEST_F(MeshReader, PlyTypesUnderEitherNameOtherElementsAndPropertiesAndObjsOtherSpellingsAreReadAsTheirFaces) {
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment from another tool\nelement vertex 3\nproperty float32 x\nproperty float64 y\n"
      "property int32 z\nproperty uint8 red\nproperty list uint8 int16 neighbours\n"
      "element face 1\nproperty uint16 flags\nproperty list uchar uint32 vertex_index\n"
      "element edge 1\nproperty int8 a\nproperty uint32 b\nproperty int c\nproperty uint d\nproperty char e\n"
      "property ushort f\nproperty short g\nproperty double h\nproperty list uint int32 k\n"
      "element material 4\nend_header\n"
      "0 0 0 255 2 1 2\n1 0 0 255 0\n0 1 0 255 1 0\n"
      "7 3 0 1 2\n"
      "-1 1 -2 2 1 -3 4 0.5 2 8 9\n";
  EXPECT_EQ(read_mesh(write("tool.ply", ply)), kTriangle);
  // A leading '+', tabs and Windows' line ends, relative indices, texture and normal indices, an
  // extension in capitals.
  const std::string obj = "v\t+0 0 0\r\nv 1\t0 0\r\nv 0 +1e0 0\r\nvn 0 0 1\r\nf -3/1/1 -2//1 -1\r\n";
  EXPECT_EQ(read_mesh(write("WINDOWS.OBJ", obj)), kTriangle);
  EXPECT_EQ(read_mesh(write("SHOUTING.PLY",
                            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
            kTriangle);
}

}  // namespace
}  // namespace anygeo
