// OBJ and PLY read back by readers written here from the formats' specifications (independent
// of the writers), and output files that appear whole or not at all.
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/encoded_bytes.hpp"
#include "io/float_text.hpp"
#include "io/mesh_sink.hpp"
#include "io/xml_text.hpp"
#include "program/parse_number.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

struct ReadMesh {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::vector<std::uint32_t>> faces;  // 0-based
  std::vector<std::string> groups;                // OBJ: each face's group
  std::vector<unsigned> rules, roots;             // PLY: each face's properties
  std::map<unsigned, std::string> rule_names;     // PLY: the header's `comment rule N = NAME`
};

ReadMesh read_obj(const std::string& path) {
  ReadMesh m;
  std::istringstream in(test::read_text(path));
  std::string line, group;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v") {
      std::array<float, 3> v;
      for (float& c : v) {
        std::string word;
        words >> word;
        c = parse_number<float>(word).value_or(NAN);
      }
      m.vertices.push_back(v);
    } else if (tag == "g") {
      words >> group;
    } else if (tag == "f") {
      m.groups.push_back(group);
      auto& f = m.faces.emplace_back();
      std::uint32_t i;
      while (words >> i) f.push_back(i - 1);
    }
  }
  return m;
}

ReadMesh read_ply(const std::string& path) {
  const std::string bytes = test::read_text(path);
  const std::size_t end = bytes.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  std::size_t vertices = 0, faces = 0;
  std::vector<std::pair<std::string, std::string>> face_scalars;  // (type, name) after the index list
  std::string element;
  std::map<unsigned, std::string> rule_names;
  while (std::getline(header, line)) {
    std::istringstream w(line);
    std::string a, b, c;
    w >> a >> b >> c;
    if (a == "format") {
      EXPECT_EQ(b, "binary_little_endian");
    }
    if (a == "element") element = b;
    if (a == "element" && b == "vertex") std::istringstream(c) >> vertices;
    if (a == "element" && b == "face") std::istringstream(c) >> faces;
    if (a == "property" && element == "face" && b != "list") face_scalars.emplace_back(b, c);
    if (a == "comment" && b == "rule")
      rule_names[static_cast<unsigned>(std::stoul(c))] = line.substr(line.find(" = ") + 3);
  }
  ReadMesh m;
  m.rule_names = std::move(rule_names);
  const char* p = bytes.data() + end + std::strlen("end_header\n");
  m.vertices.resize(vertices);
  std::memcpy(m.vertices.data(), p, vertices * 12);
  p += vertices * 12;
  for (std::size_t f = 0; f < faces; ++f) {
    const auto n = static_cast<unsigned char>(*p++);
    auto& face = m.faces.emplace_back(n);
    std::memcpy(face.data(), p, n * 4);
    p += n * 4;
    for (const auto& [type, name] : face_scalars) {
      unsigned value = 0;
      const std::size_t bytes = type == "uchar" ? 1 : type == "ushort" ? 2 : 4;
      EXPECT_TRUE(type == "uchar" || type == "ushort" || type == "uint") << type;
      std::memcpy(&value, p, bytes);
      p += bytes;
      (name == "rule" ? m.rules : m.roots).push_back(value);
    }
  }
  EXPECT_EQ(p, bytes.data() + bytes.size());
  return m;
}

// The faces of a read mesh as records, to compare with what the runtime made.
std::vector<test::FaceRecord> records(const ReadMesh& m) {
  std::vector<test::FaceRecord> out;
  for (const auto& f : m.faces) {
    test::FaceRecord r{static_cast<std::uint32_t>(f.size())};
    for (std::uint32_t i : f)
      for (float c : m.vertices.at(i)) r.push_back(std::bit_cast<std::uint32_t>(c));
    out.push_back(std::move(r));
  }
  return out;
}

enum class MeshFormat { obj, ply };

// Writes generation g as the CLI does: a streaming sink over a parallel run, then close, commit.
void write_mesh(const Subdivision& s, int g, MeshFormat format, Weld weld, const std::string& path, int threads = 1,
                int units_per_task = 8, std::optional<MeshCounts> predicted = std::nullopt) {
  AtomicFile file(path);
  MeshInfo info{g, weld, "test", {}, predicted, {}};
  for (const RuleProgram& r : s.rules) info.rule_names.push_back(r.name);
  auto sink = format == MeshFormat::obj ? make_obj_sink(file, info) : make_ply_sink(file, info);
  test::run_vm(s, RunOptions{g, Unmatched::keep, threads, units_per_task}, *sink);
  sink->close();
  file.commit();
}

std::size_t distinct_corners(const std::vector<test::FaceRecord>& faces) {
  std::set<std::array<std::uint32_t, 3>> corners;
  for (const auto& f : faces)
    for (std::uint32_t c = 0; c < f[0]; ++c) corners.insert({f[1 + 3 * c], f[2 + 3 * c], f[3 + 3 * c]});
  return corners.size();
}

class Writers : public testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }
  test::TempDir dir_{"writers"};
};

// Names from files and materials go into SVG and 3MF attributes: "R&D <west>.rules" must not end
// the attribute or start an element, and an attribute holds no line break.
TEST(XmlText, MarkupCharactersBecomeEntitiesAndLineBreaksSpaces) {
  EXPECT_EQ(xml_escaped("R&D <west> \"2\".rules"), "R&amp;D &lt;west&gt; &quot;2&quot;.rules");
  EXPECT_EQ(xml_escaped("glass\r\nsteel\n"), "glass  steel ");
  EXPECT_EQ(xml_escaped("it's plain"), "it's plain");  // attributes are quoted with ", not '
  EXPECT_EQ(xml_escaped(""), "");
}

TEST_F(Writers, AnObjFileReadsBackToTheSameFacesBitForBit) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  for (Weld weld : {Weld::unit, Weld::global, Weld::none}) {
    write_mesh(s, 4, MeshFormat::obj, weld, path("g4.obj"));
    const ReadMesh read = read_obj(path("g4.obj"));
    EXPECT_EQ(read.faces.size(), 1028u);
    EXPECT_EQ(test::sorted(records(read)), test::sorted(test::run_generation(s, 4)));
  }
}

TEST_F(Writers, APlyFileReadsBackToTheSameFacesBitForBit) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  for (Weld weld : {Weld::unit, Weld::global, Weld::none}) {
    write_mesh(s, 7, MeshFormat::ply, weld, path("g7.ply"), 2);
    const ReadMesh read = read_ply(path("g7.ply"));
    EXPECT_EQ(read.faces.size(), 190696u);
    EXPECT_EQ(test::sorted(records(read)), test::sorted(test::run_generation(s, 7)));
  }
}

TEST_F(Writers, ObjGroupsAndPlyPropertiesNameTheRuleThatMadeEachFace) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  write_mesh(s, 4, MeshFormat::obj, Weld::unit, path("g4.obj"), 2);
  write_mesh(s, 4, MeshFormat::ply, Weld::unit, path("g4.ply"), 2);
  const ReadMesh obj = read_obj(path("g4.obj")), ply = read_ply(path("g4.ply"));
  ASSERT_EQ(obj.groups.size(), 1028u);
  ASSERT_EQ(ply.rules.size(), 1028u);
  const std::map<std::size_t, std::string> only_maker{{8, "Q12"}, {5, "O10"}};  // octagons and pentagons
  for (std::size_t f = 0; f < 1028; ++f) {
    const std::string rule = s.rules.at(ply.rules[f]).name;
    EXPECT_EQ(obj.groups[f], "g4_" + rule);
    EXPECT_EQ(ply.roots[f], 0u);
    if (auto it = only_maker.find(ply.faces[f].size()); it != only_maker.end()) {
      EXPECT_EQ(rule, it->second);
    }
  }
}

TEST_F(Writers, APlyFileOfMoreThan255RulesKeepsEveryRuleAndTheStartShapeApart) {
  // 260 panels, each its own rule (its parameter differs); ten of them left as start faces.
  std::ofstream(path("wide.facade")) << "columns 260 of 1\nrows 1 of 1\npanel all use \""
                                     << test::source_path("rules/lib/q10.rules")
                                     << "\" (u = 0.2 + column / 1000) generation 1\npanel columns 1..10 generation 0\n";
  std::string out;
  ASSERT_EQ(test::run_command(std::string(ANYGEO_RUN) + " " + path("wide.facade") + " -o " + path("wide.ply"), out), 0)
      << out;
  const ReadMesh ply = read_ply(path("wide.ply"));
  ASSERT_EQ(ply.rule_names.size(), 261u);
  const unsigned start = ply.rule_names.rbegin()->first;
  EXPECT_EQ(ply.rule_names.rbegin()->second, "start shape");
  EXPECT_EQ(std::prev(ply.rule_names.rbegin())->first, 259u);  // the rules are 0 to 259, the start shape above
  std::map<unsigned, int> faces_by_rule;
  for (unsigned r : ply.rules) ++faces_by_rule[r];
  EXPECT_EQ(faces_by_rule[start], 10);
  faces_by_rule.erase(start);
  EXPECT_EQ(faces_by_rule.size(), 250u);
  for (const auto& [rule, faces] : faces_by_rule) {
    EXPECT_EQ(faces, 4) << "rule " << rule;
    EXPECT_TRUE(ply.rule_names.count(rule)) << "rule " << rule;
  }
}

TEST_F(Writers, GlobalWeldingWritesEachDistinctCornerOnceAndUnitWeldingAtLeastOnce) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  const std::size_t distinct = distinct_corners(test::run_generation(s, 7));
  write_mesh(s, 7, MeshFormat::ply, Weld::global, path("global.ply"));
  write_mesh(s, 7, MeshFormat::ply, Weld::unit, path("unit.ply"));
  EXPECT_EQ(read_ply(path("global.ply")).vertices.size(), distinct);
  const std::size_t unit = read_ply(path("unit.ply")).vertices.size();
  EXPECT_GT(unit, distinct);
  EXPECT_LT(unit, 707144u);  // fewer than one vertex per corner
}

TEST_F(Writers, WithoutWeldingEveryCornerIsAVertexOfItsOwnInTheFaceOrder) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  for (MeshFormat format : {MeshFormat::obj, MeshFormat::ply}) {
    const std::string ext = format == MeshFormat::obj ? "obj" : "ply";
    write_mesh(s, 6, format, Weld::none, path("none." + ext), 2, 3);
    write_mesh(s, 6, format, Weld::unit, path("unit." + ext), 2, 3);
    const auto read = [&](const std::string& name) {
      return format == MeshFormat::obj ? read_obj(path(name)) : read_ply(path(name));
    };
    const ReadMesh none = read("none." + ext), unit = read("unit." + ext);
    std::size_t corners = 0;
    for (const auto& f : none.faces)
      for (std::uint32_t i : f) EXPECT_EQ(i, corners++) << ext;
    EXPECT_EQ(none.vertices.size(), corners) << ext;
    EXPECT_LT(unit.vertices.size(), corners) << ext;
    // The same faces in the same order, position for position, as the welded file's.
    EXPECT_TRUE(records(none) == records(unit)) << ext;
    EXPECT_EQ(none.groups, unit.groups);
    EXPECT_EQ(none.rules, unit.rules);
    EXPECT_EQ(none.roots, unit.roots);
  }
}

TEST_F(Writers, AnUnweldedPlyOfPredictedCountsWrittenInPlaceIsTheSameFileForEveryThreadCount) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  write_mesh(s, 6, MeshFormat::ply, Weld::none, path("appended.ply"));
  const std::string appended = test::read_text(path("appended.ply"));
  const MeshCounts g6{33560, 124632};
  for (int threads : {1, 2, 3})
    for (int units : {1, 5}) {
      write_mesh(s, 6, MeshFormat::ply, Weld::none, path("in_place.ply"), threads, units, g6);
      EXPECT_TRUE(test::read_text(path("in_place.ply")) == appended)
          << "threads " << threads << ", units per task " << units;
    }
  // A run that makes other counts than predicted fails, and leaves no file.
  for (const MeshCounts wrong : {MeshCounts{33560, 124631}, MeshCounts{33561, 124633}}) {
    EXPECT_THROW(write_mesh(s, 6, MeshFormat::ply, Weld::none, path("wrong.ply"), 2, 1, wrong), std::logic_error);
    EXPECT_FALSE(fs::exists(path("wrong.ply")));
  }
}

TEST_F(Writers, AnUnweldedPlyReadByPythonHasTheWeldedFilesFacesCornerByCorner) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  write_mesh(s, 6, MeshFormat::ply, Weld::none, path("none.ply"), 2);
  write_mesh(s, 6, MeshFormat::ply, Weld::global, path("global.ply"), 2);
  // A reader of its own, from the format's specification: each face as its corners' positions.
  std::ofstream(path("faces.py")) << R"(import struct, sys
def faces(name):
    data = open(name, "rb").read()
    end = data.index(b"end_header\n") + len("end_header\n")
    counts = {}
    for line in data[:end].decode().splitlines():
        w = line.split()
        if w[0] == "element": counts[w[1]] = int(w[2])
    rule = 1 if b"property uchar rule" in data[:end] else 2 if b"property ushort rule" in data[:end] else 4
    p = end
    v = [data[p + 12 * i:p + 12 * i + 12] for i in range(counts["vertex"])]
    p += 12 * counts["vertex"]
    out = []
    for _ in range(counts["face"]):
        n = data[p]
        idx = struct.unpack_from("<%di" % n, data, p + 1)
        out.append(b"".join(v[i] for i in idx))
        p += 1 + 4 * n + rule + 4
    assert p == len(data)
    return counts["vertex"], sum(len(f) // 12 for f in out), out
nv, corners, a = faces(sys.argv[1])
_, _, b = faces(sys.argv[2])
print(nv, corners, len(a), a == b)
)";
  std::string out;
  ASSERT_EQ(test::run_command("/usr/bin/python3 " + path("faces.py") + " " + path("none.ply") + " " +
                                  path("global.ply"),
                              out),
            0)
      << out;
  EXPECT_EQ(out, "124632 124632 33560 True\n");
}

TEST_F(Writers, FilesAreByteIdenticalForEveryThreadCountAndTaskSize) {
  const Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  for (MeshFormat format : {MeshFormat::obj, MeshFormat::ply})
    for (Weld weld : {Weld::unit, Weld::global, Weld::none}) {
      write_mesh(s, 6, format, weld, path("reference"), 1, 8);
      const std::string reference = test::read_text(path("reference"));
      for (int threads : {2, 3})
        for (int units : {1, 3, 16}) {
          write_mesh(s, 6, format, weld, path("other"), threads, units);
          EXPECT_TRUE(test::read_text(path("other")) == reference)
              << "threads " << threads << ", units per task " << units;
        }
    }
}

// A part's bytes grow from kilobytes past the 2 MiB where they move to huge pages, and keep what
// was written each time.
TEST(EncodedBytes, GrowingKeepsWhatWasWrittenAndDropGivesBackWhatWasNot) {
  EncodedBytes bytes;
  std::string expected;
  for (std::size_t piece = 1000; expected.size() < (5u << 20); piece *= 2) {
    char* at = bytes.extend(piece + 10);
    for (std::size_t i = 0; i < piece; ++i) at[i] = static_cast<char>('a' + (expected.size() + i) % 23);
    bytes.drop(10);
    for (std::size_t i = 0; i < piece; ++i) expected += static_cast<char>('a' + expected.size() % 23);
    ASSERT_EQ(bytes.size(), expected.size());
    ASSERT_TRUE(std::string_view(bytes.data(), bytes.size()) == expected) << "after " << expected.size() << " bytes";
  }
  bytes.clear();
  EXPECT_EQ(bytes.size(), 0u);
  bytes.reserve(1);  // never shrinks
  std::memcpy(bytes.extend(3), "end", 3);
  EXPECT_EQ(std::string_view(bytes.data(), bytes.size()), "end");
}

TEST_F(Writers, AFileThatIsNotCommittedLeavesNothingBehind) {
  {
    AtomicFile file(path("never.obj"));
    file.write("v 0 0 0\n");
  }
  EXPECT_TRUE(dir_.empty());
}

TEST_F(Writers, AnUnwritablePathFailsWithTheReasonBeforeAnythingIsWritten) {
  try {
    AtomicFile file(path("missing/dir/out.obj"));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/dir/out.obj: cannot create: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(dir_.empty());
}

// The OBJ writer's own float text must be to_chars' byte for byte (the golden files hold it). Every
// float was compared once (4,294,967,296 bit patterns, none differed); this keeps a spread of them
// and the edges: zeros, infinities, NaN, subnormals, whole numbers past 2^24, scientific ones.
TEST(ShortestFloatText, IsWhatToCharsWritesForASpreadOfAllFloatsAndTheEdges) {
  std::vector<float> values{0.0f,
                            -0.0f,
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::denorm_min(),
                            std::numeric_limits<float>::min(),
                            std::numeric_limits<float>::max(),
                            16777217.0f,
                            33871888.0f,
                            1e-4f,
                            1e-5f,
                            123456.7f,
                            0.1f,
                            -0.5f,
                            1.0f,
                            10.0f,
                            1e10f};
  for (std::uint64_t bits = 0; bits < (1ull << 32); bits += 4093)
    values.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
  for (float v : values) {
    char expected[32], written[32];
    char* expected_end = std::to_chars(expected, expected + sizeof expected, v).ptr;
    char* written_end = write_shortest(v, written);
    ASSERT_EQ(std::string(expected, expected_end), std::string(written, written_end))
        << std::bit_cast<std::uint32_t>(v);
  }
}

// parse_number's floats come from fast_float (Emscripten's libc++ has no floating from_chars):
// the same values and the same refusals as libstdc++'s from_chars, out-of-range ones included.
TEST(FloatText, IsReadAsFromCharsReadsItAndRefusedWhereFromCharsRefusesIt) {
  const std::vector<std::string> texts{"0",
                                       "-0",
                                       "1",
                                       "-1.5",
                                       "0.1",
                                       ".5",
                                       "5.",
                                       "1e10",
                                       "1E-5",
                                       "3.4028235e38",
                                       "3.5e38",
                                       "1e39",
                                       "-1e39",
                                       "1e-45",
                                       "1.4e-45",
                                       "1e-46",
                                       "0e-99",
                                       "0.000",
                                       "inf",
                                       "-inf",
                                       "infinity",
                                       "nan",
                                       "-nan",
                                       "+1",
                                       " 1",
                                       "1 ",
                                       "1e",
                                       "e5",
                                       "-",
                                       "",
                                       "0x10",
                                       "1.2.3",
                                       "123456789012345678901234567890",
                                       "1e-38",
                                       "1.17549435e-38",
                                       "2.5e-39"};
  for (const std::string& text : texts) {
    float expected = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), expected);
    const bool accepted = error == std::errc() && end == text.data() + text.size();
    const std::optional<float> parsed = parse_number<float>(text);
    ASSERT_EQ(parsed.has_value(), accepted) << '"' << text << '"';
    if (accepted) {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(*parsed), std::bit_cast<std::uint32_t>(expected)) << text;
    }
  }
  for (std::uint64_t bits = 0; bits < (1ull << 32); bits += 65521) {  // every shortest text reads back
    const float v = std::bit_cast<float>(static_cast<std::uint32_t>(bits));
    char text[32];
    char* end = std::to_chars(text, text + sizeof text, v).ptr;
    const std::optional<float> parsed = parse_number<float>(std::string_view(text, end - text));
    ASSERT_TRUE(parsed.has_value()) << std::string(text, end);
    if (v == v) {
      EXPECT_EQ(std::bit_cast<std::uint32_t>(*parsed), std::bit_cast<std::uint32_t>(v)) << std::string(text, end);
    }
  }
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

// Coloured by generation, each face takes the colour of the generation it was made in, and the
// legend lists those present: a framed panel's kept glass (1) against its border (3).
TEST(Coloring, ByGenerationEachFaceHasTheColourOfItsOwnAndTheLegendThoseThatOccur) {
  const Subdivision s = test::compile_file("examples/choices/framed_centre.rules");
  RunOptions options;
  options.generations = 3;
  SceneSink sink(3, false, true);
  test::run_vm(s, options, sink.sink());
  const Scene& scene = sink.scene();
  const Coloring coloring(ColorBy::generation, scene, {});
  ASSERT_EQ(coloring.legend().entries.size(), 2u);
  EXPECT_EQ(coloring.legend().entries[0].first, "1");
  EXPECT_EQ(coloring.legend().entries[1].first, "3");
  std::size_t glass = 0;
  for (std::size_t f = 0; f < scene.face_count(); ++f) {
    const Rgb expected = coloring.legend().entries[scene.faces.generation_made[f] == 1 ? 0 : 1].second;
    EXPECT_EQ(coloring.of(f).r, expected.r);
    glass += scene.faces.generation_made[f] == 1;
  }
  EXPECT_EQ(glass, 1u);
  EXPECT_NE(coloring.legend().entries[0].second.r, coloring.legend().entries[1].second.r);
}

// A scene of triangles with these areas (and jaggedness the same), materials as given.
Scene triangles_with(const std::vector<float>& areas, const std::vector<std::uint32_t>& materials = {}) {
  Scene scene;
  for (const float area : areas) {
    scene.faces.positions.insert(scene.faces.positions.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    scene.starts.push_back(static_cast<std::uint32_t>(scene.faces.positions.size()));
    scene.faces.rule.push_back(kStartShape);
    scene.faces.root.push_back(0);
    scene.faces.area.push_back(area);
    scene.faces.jaggedness.push_back(area);
  }
  scene.faces.material.assign(materials.begin(), materials.end());
  return scene;
}

bool same(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Areas span orders of magnitude: the ramp runs over the positive finite ones on a log scale, a
// face of no area at its low end, one that overflowed at its high end.
TEST(Coloring, ByAreaTheLogRampSpansThePositiveFiniteValuesAndPinsTheRestToItsEnds) {
  const Scene scene = triangles_with({1, 100, 10, 0, INFINITY, NAN, -5});
  for (const ColorBy by : {ColorBy::area, ColorBy::jaggedness}) {
    const Coloring coloring(by, scene, {});
    EXPECT_TRUE(coloring.legend().ramp);
    ASSERT_EQ(coloring.legend().entries.size(), 2u);
    EXPECT_EQ(coloring.legend().entries[0].first, "1");
    EXPECT_EQ(coloring.legend().entries[1].first, "100");
    EXPECT_TRUE(same(coloring.of(0), Coloring::ramp(0)));
    EXPECT_TRUE(same(coloring.of(1), Coloring::ramp(1)));
    EXPECT_TRUE(same(coloring.of(2), Coloring::ramp(0.5f)));
    EXPECT_TRUE(same(coloring.of(3), Coloring::ramp(0)));  // no area
    EXPECT_TRUE(same(coloring.of(4), Coloring::ramp(1)));  // overflowed
    EXPECT_TRUE(same(coloring.of(5), Coloring::ramp(0)));  // NaN
    EXPECT_TRUE(same(coloring.of(6), Coloring::ramp(0)));
  }
  EXPECT_EQ(Coloring(ColorBy::area, scene, {}).legend().title, "area (log scale)");
  // One value, or none that is positive: the ramp's middle, its ends both that value (or 1).
  const Scene flat = triangles_with({4, 4});
  EXPECT_TRUE(same(Coloring(ColorBy::area, flat, {}).of(1), Coloring::ramp(0.5f)));
  EXPECT_EQ(Coloring(ColorBy::area, triangles_with({0, -1}), {}).legend().entries[1].first, "1");
}

TEST(Coloring, ByMaterialAProgramWithoutMaterialsIsOneColourNamedNoMaterial) {
  const Scene scene = triangles_with({1, 1});
  const Coloring coloring(ColorBy::material, scene, {});
  ASSERT_EQ(coloring.legend().entries.size(), 1u);
  EXPECT_EQ(coloring.legend().entries[0].first, "no material");
  EXPECT_TRUE(same(coloring.of(1), material_color(0)));
  // A material index past the names (a mesh of another run) falls back to none.
  const Scene stray = triangles_with({1, 1}, {1, 7});
  const Coloring named(ColorBy::material, stray, {}, {"", "bronze"});
  EXPECT_TRUE(same(named.of(1), material_color(0)));
  EXPECT_TRUE(same(named.of(0), material_color(1)));
}

TEST(Coloring, EachChoiceIsReadByItsNameAndAnotherIsAnErrorListingThem) {
  EXPECT_EQ(parse_color_by("size"), ColorBy::size);
  EXPECT_EQ(parse_color_by("generation"), ColorBy::generation);
  EXPECT_EQ(parse_color_by("rule"), ColorBy::rule);
  EXPECT_EQ(parse_color_by("area"), ColorBy::area);
  EXPECT_EQ(parse_color_by("jaggedness"), ColorBy::jaggedness);
  try {
    parse_color_by("colour");
    ADD_FAILURE() << "a choice that is not one";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "--color-by colour: the choices are size, generation, rule, material, area, jaggedness");
  }
}

}  // namespace
}  // namespace anygeo
