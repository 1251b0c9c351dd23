// Materials in every export, read back by readers that are not the writers: a parser of OBJ and
// MTL lines and of PLY's binary records written here from the formats' specifications, assimp,
// ezdxf and the Khronos glTF validator. Each face's material in a file is the one the VM gave it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "api/anygeo.hpp"
#include "io/colors.hpp"
#include "io/material_library.hpp"
#include "io/scene.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

constexpr int kGeneration = 3;
const std::vector<std::string> kMaterials = {"", "brass", "stained glass"};

// Subdivision 43 with materials set by hand, as a front end's `material "..."` sets them: Q12's
// first child brass, its second stained glass, T9's first stained glass; every other child inherits,
// so that faces of all three (none included) reach the last generation.
Program with_materials() {
  Subdivision s = test::compile_file("rules/q12_t9_p2_o10.rules");
  s.materials = kMaterials;
  for (RuleProgram& r : s.rules) {
    if (r.name == "Q12") r.children.at(0).material = 1, r.children.at(1).material = 2;
    if (r.name == "T9") r.children.at(0).material = 2;
  }
  s.attributes.materials = true;
  return make_program(std::move(s));
}

// Each face of the last generation as the sink sees it, in the run's order (the files' order).
class MaterialsSink final : public Sink {
 public:
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override {
    if (generation != kGeneration) return;
    for (std::size_t i = begin; i < begin + count; ++i) {
      materials.push_back(batch.material()[i]);
      sizes.push_back(batch.size());
      rules.push_back(batch.rule()[i]);
    }
  }
  std::unique_ptr<Sink> fork() override { return std::make_unique<MaterialsSink>(); }
  void join(Sink& sink) override {
    auto& part = static_cast<MaterialsSink&>(sink);
    materials.insert(materials.end(), part.materials.begin(), part.materials.end());
    sizes.insert(sizes.end(), part.sizes.begin(), part.sizes.end());
    rules.insert(rules.end(), part.rules.begin(), part.rules.end());
    part = MaterialsSink{};
  }
  std::vector<std::uint32_t> materials, rules;
  std::vector<int> sizes;
};

class Materials : public testing::Test {
 protected:
  void SetUp() override {
    run(program_, settings(), &faces_);
    std::set<std::uint32_t> used(faces_.materials.begin(), faces_.materials.end());
    ASSERT_EQ(used, (std::set<std::uint32_t>{0, 1, 2})) << "the test needs faces of every material";
  }
  static RunSettings settings() {
    RunSettings r;
    r.generations = kGeneration;
    r.threads = 2;
    r.units_per_task = 1;  // many parts: each unit must say its material, whatever came before
    return r;
  }
  std::string write(const std::string& name, ColorBy color_by = ColorBy::size) {
    WriterSettings w;
    w.comment = "materials";
    w.color_by = color_by;
    w.materials = program_.material_names();
    Writer writer(dir_.path(name), program_.rule_names(), kGeneration, w);
    run(program_, settings(), &writer.sink());
    writer.commit();
    return dir_.path(name);
  }
  std::size_t triangles_of(std::uint32_t material) const {
    std::size_t n = 0;
    for (std::size_t f = 0; f < faces_.sizes.size(); ++f)
      n += faces_.materials[f] == material ? faces_.sizes[f] - 2 : 0;
    return n;
  }
  static std::string python(const std::string& script) {
    std::string out;
    EXPECT_EQ(test::run_command("/usr/bin/python3 -c \"" + script + "\"", out), 0) << out;
    return out;
  }

  Program program_ = with_materials();
  MaterialsSink faces_;
  test::TempDir dir_{"materials"};
};

TEST_F(Materials, AProgramNamesItsMaterialsAndOneWithoutNamesNone) {
  EXPECT_EQ(program_.material_names(), kMaterials);
  EXPECT_TRUE(make_program(test::compile_file("rules/q12_t9_p2_o10.rules")).material_names().empty());
}

TEST_F(Materials, TheObjSaysEachFacesMaterialWithUsemtlAndItsLibraryBesideItDeclaresThemInTheirColours) {
  const std::string obj = write("g3.obj");
  std::istringstream in(test::read_text(obj));
  std::string line, library;
  std::map<std::string, std::uint32_t> index{{"default", 0}, {"brass", 1}, {"stained_glass", 2}};
  std::vector<std::uint32_t> materials;
  std::uint32_t current = 0xFFFFFFFF;
  while (std::getline(in, line)) {
    if (line.rfind("mtllib ", 0) == 0) library = line.substr(7);
    if (line.rfind("usemtl ", 0) == 0) current = index.at(line.substr(7));
    if (line.rfind("f ", 0) == 0) materials.push_back(current);
  }
  EXPECT_EQ(library, "g3.mtl");
  EXPECT_EQ(materials, faces_.materials);

  std::istringstream mtl(test::read_text(dir_.path("g3.mtl")));
  std::vector<std::string> declared;
  while (std::getline(mtl, line)) {
    if (line.rfind("newmtl ", 0) == 0) declared.push_back(line.substr(7));
    if (line.rfind("Kd ", 0) == 0) {
      const Rgb c = material_color(static_cast<std::uint32_t>(declared.size() - 1));
      EXPECT_EQ(line, fmt::format("Kd {} {} {}", c.r, c.g, c.b));
    }
  }
  EXPECT_EQ(declared, (std::vector<std::string>{"default", "brass", "stained_glass"}));
}

TEST(MaterialNames, NoTwoMaterialsShareAnObjNameNotEvenTheFacesOfNone) {
  EXPECT_EQ(obj_material_names({"", "default", "a b", "a_b", "a_b_2"}),
            (std::vector<std::string>{"default_2", "default", "a_b", "a_b_2", "a_b_2_2"}));
  EXPECT_EQ(obj_material_names({"", "brass"}), (std::vector<std::string>{"default", "brass"}));
  EXPECT_TRUE(obj_material_names({}).empty());
}

TEST_F(Materials, AssimpReadsTheObjsMaterialsFromItsLibrary) {
  const std::string obj = write("g3.obj");
  std::string info;
  ASSERT_EQ(test::run_command("assimp info " + obj, info), 0) << info;
  for (const char* name : {"brass", "stained_glass", "default"}) EXPECT_NE(info.find(name), std::string::npos) << info;
  EXPECT_EQ(info.find("failed to locate"), std::string::npos) << info;
}

TEST_F(Materials, ThePlyHasEachFacesMaterialAsAPropertyAndNamesThemInItsHeader) {
  const std::string text = test::read_text(write("g3.ply"));
  const std::size_t end = text.find("end_header\n") + 11;
  const std::string header = text.substr(0, end);
  EXPECT_NE(header.find("comment material 1 brass\ncomment material 2 stained glass\n"), std::string::npos) << header;
  EXPECT_NE(header.find("property uint root\nproperty uchar material\nend_header\n"), std::string::npos) << header;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(header, m, std::regex(R"(element vertex (\d+)\n[^]*element face (\d+)\n)")));
  const std::size_t vertices = std::stoul(m[1]), faces = std::stoul(m[2]);
  ASSERT_EQ(faces, faces_.materials.size());
  // A face: uchar n, n int32 indices, uchar rule, uint root, uchar material.
  std::size_t at = end + vertices * 12;
  std::vector<std::uint32_t> materials;
  for (std::size_t f = 0; f < faces; ++f) {
    const auto n = static_cast<unsigned char>(text.at(at));
    at += 1 + 4 * n + 1 + 4;
    materials.push_back(static_cast<unsigned char>(text.at(at)));
    at += 1;
  }
  EXPECT_EQ(at, text.size());
  EXPECT_EQ(materials, faces_.materials);
}

TEST_F(Materials, TheDxfPutsEachFaceOnItsMaterialsLayerDeclaredInTheMaterialsColour) {
  const std::string dxf = write("g3.dxf");
  const std::string out =
      python("import ezdxf; d = ezdxf.readfile('" + dxf +
             "'); print(' '.join(e.dxf.layer.replace(' ', '+') for e in "
             "d.modelspace().query('3DFACE'))); print(d.layers.get('brass').rgb, d.layers.get('stained glass').rgb)");
  const std::vector<std::string> names = program_.rule_names();
  std::string expected;
  for (std::size_t f = 0; f < faces_.materials.size(); ++f) {
    const std::uint32_t m = faces_.materials[f];
    const std::string layer = m ? kMaterials[m] : fmt::format("g{}_{}", kGeneration, names.at(faces_.rules[f]));
    for (int t = 0; t + 2 < faces_.sizes[f]; ++t) {
      if (!expected.empty()) expected += ' ';
      expected += std::regex_replace(layer, std::regex(" "), "+");
    }
  }
  const auto rgb = [](std::uint32_t m) {
    const Rgb c = material_color(m);
    const auto byte = [](float v) { return static_cast<int>(std::lround(v * 255)); };
    return fmt::format("({}, {}, {})", byte(c.r), byte(c.g), byte(c.b));
  };
  EXPECT_EQ(out, expected + "\n" + rgb(1) + " " + rgb(2) + "\n");
}

TEST_F(Materials, TheGlbHasAMaterialPerNameAPrimitiveOfEachMaterialsFacesAndPassesTheValidator) {
  const std::string glb = write("g3.glb");
  std::string report;
  ASSERT_EQ(test::run_command("node " + test::source_path("tools/validate_gltf.mjs") + " " + glb, report), 0) << report;
  EXPECT_NE(report.find("\"errors\":0,\"warnings\":0"), std::string::npos) << report;
  // The JSON chunk: after the 12-byte header, its length and type.
  const std::string out =
      python("import json, struct; b = open('" + glb +
             "', 'rb').read(); n = struct.unpack('<I', b[12:16])[0]; "
             "j = json.loads(b[20:20 + n]); print([m['name'] for m in j['materials']]); "
             "print([(p['material'], j['accessors'][p['indices']]['count']) for p in j['meshes'][0]['primitives']]); "
             "print([m['pbrMetallicRoughness'].get('baseColorFactor') is not None for m in j['materials']])");
  EXPECT_EQ(out, fmt::format("['faces', 'brass', 'stained glass']\n[(0, {}), (1, {}), (2, {})]\n[False, True, True]\n",
                             3 * triangles_of(0), 3 * triangles_of(1), 3 * triangles_of(2)));
  std::string info;
  ASSERT_EQ(test::run_command("assimp info " + glb, info), 0) << info;
  EXPECT_NE(info.find("stained glass"), std::string::npos) << info;
}

TEST_F(Materials, ColouringByMaterialGivesEachFaceItsMaterialsColourAndTheLegendTheNamesPresent) {
  EXPECT_EQ(parse_color_by("material"), ColorBy::material);
  Scene scene;
  for (std::uint32_t m : {2u, 0u, 2u}) {
    scene.faces.positions.insert(scene.faces.positions.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    scene.starts.push_back(static_cast<std::uint32_t>(scene.faces.positions.size()));
    scene.faces.rule.push_back(kStartShape);
    scene.faces.root.push_back(0);
    scene.faces.material.push_back(m);
  }
  const Coloring coloring(ColorBy::material, scene, {}, kMaterials);
  ASSERT_EQ(coloring.legend().entries.size(), 2u);
  EXPECT_EQ(coloring.legend().entries[0].first, "no material");
  EXPECT_EQ(coloring.legend().entries[1].first, "stained glass");
  for (std::size_t f = 0; f < 3; ++f) EXPECT_EQ(coloring.of(f).r, material_color(scene.faces.material[f]).r);
  EXPECT_NE(material_color(1).r, material_color(2).r);
  // Pictures of it are written.
  for (const char* name : {"g3.png", "g3.svg"}) EXPECT_FALSE(test::read_text(write(name, ColorBy::material)).empty());
}

TEST_F(Materials, PartsOfARunMergeIntoItsObjWithItsLibraryAndItsPlyByteForByte) {
  for (const char* format : {"obj", "ply"}) {
    const std::string whole = write(fmt::format("g3.{}", format));
    std::vector<std::string> parts;
    for (int k = 1; k <= 3; ++k) {
      RunSettings part = settings();
      part.part = parse_part(fmt::format("{}/3", k));
      WriterSettings w;
      w.comment = "materials";
      parts.push_back(dir_.path(fmt::format("g3.{}.{}", k, format)));
      Plan p = plan(program_, part);
      Writer writer(parts.back(), p, w);
      const RunReport report = execute(p, {&writer.sink()});
      writer.commit();
      write_manifest(parts.back(), part_manifest(p, report, &writer, "rules", "run"));
    }
    const std::string merged = dir_.path(fmt::format("merged.{}", format));
    merge_parts(merged, parts);
    EXPECT_EQ(test::read_text(merged), std::regex_replace(test::read_text(whole), std::regex("g3\\.mtl"), "merged.mtl"))
        << format;
  }
  EXPECT_EQ(test::read_text(dir_.path("merged.mtl")), test::read_text(dir_.path("g3.mtl")));
}

TEST_F(Materials, ArraysHoldEachFacesMaterialInTheFilesOrder) {
  Plan planned = plan(program_, settings());
  MeshArrays arrays;
  ArrayOutput output(planned, arrays, ArraySettings{});
  execute(planned, {&output.sink()});
  output.close();
  EXPECT_EQ(std::vector<std::uint32_t>(arrays.material.begin(), arrays.material.end()), faces_.materials);
}

}  // namespace
}  // namespace anygeo
