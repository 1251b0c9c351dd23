// Every kind of output anygeo-run makes, byte for byte as it is: Subdivision 43, a Crown Hall
// prototype and a --start mesh in each format, solids and frames as STL and 3MF, cut sheets, and
// the text of --stats and --dump. A change that is meant to keep the outputs (a restructuring, a
// faster writer) must pass this unchanged.
//
// Text printed on stdout is kept whole in tests/golden/NAME. Files written with -o are too large
// for the repository (up to 6 MB each), so tests/golden/outputs.manifest keeps one line per file:
// its name, its size in bytes and a 128-bit FNV-1a hash of its bytes. ANYGEO_UPDATE_GOLDEN=1
// rewrites the goldens from this build (review the diff before committing).
//
// Every command runs from the repository root with relative paths, because the outputs name the
// rule files as they were given (`# anygeo rules/q12_t9_p2_o10.rules generation 6`), and a golden
// must not depend on where the repository is checked out.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>

#include "tests/support.hpp"

namespace anygeo {
namespace {

enum class Kept { whole, hashed };  // stdout kept as a text golden; the -o file as its size and hash

struct Golden {
  std::string name;       // the golden file's or the manifest line's name; a hashed one's extension picks the format
  std::string arguments;  // anygeo-run's, from the repository root
  Kept kept;
  std::string output = "-o";  // the flag that names a hashed one's file
};

const std::string kSub43 = "rules/q12_t9_p2_o10.rules";
const std::string kPrototype = "examples/crown-hall/prototype-1.facade";
const std::string kBuilding = kSub43 + " --start examples/crown-hall/building.obj";

// Generation 4 for DXF rather than 6: generation 6's DXF is 50 MB and takes 10 s to write, and
// generation 4 already has every rule's layer and every entity. Crown Hall's prototype as DXF is
// left out for the same reason (27 MB, 5 s); the prototype's other files cover the facade.
const std::vector<Golden> kGoldens = {
    {"sub43_g6.obj", kSub43 + " -g 6 -j 2", Kept::hashed},
    {"sub43_g6.ply", kSub43 + " -g 6 -j 2", Kept::hashed},
    {"sub43_g4.dxf", kSub43 + " -g 4 -j 2", Kept::hashed},
    {"sub43_g6.glb", kSub43 + " -g 6 -j 2", Kept::hashed},
    {"sub43_g6.svg", kSub43 + " -g 6 -j 2", Kept::hashed},
    {"sub43_g6.png", kSub43 + " -g 6 -j 2", Kept::hashed},
    {"sub43_g6.stats", kSub43 + " -g 6 --stats -j 2", Kept::whole},
    {"sub43_g9.stats", kSub43 + " -g 9 --stats -j 2", Kept::whole},
    {"sub43.dump", kSub43 + " --dump", Kept::whole},
    {"crown_hall_prototype_1.obj", kPrototype + " -j 2", Kept::hashed},
    {"crown_hall_prototype_1.ply", kPrototype + " -j 2", Kept::hashed},
    {"crown_hall_prototype_1.glb", kPrototype + " -j 2", Kept::hashed},
    {"crown_hall_prototype_1.svg", kPrototype + " -j 2", Kept::hashed},
    {"crown_hall_prototype_1.png", kPrototype + " -j 2", Kept::hashed},
    {"building_frame_face_g3.obj", kBuilding + " --frame face -g 3 -j 2", Kept::hashed},
    {"building_frame_face_g3.ply", kBuilding + " --frame face -g 3 -j 2", Kept::hashed},
    {"building_frame_world_g2.ply", kBuilding + " --frame world -g 2 -j 2", Kept::hashed},
    {"sub43_g6.stl", kSub43 + " -g 6 --solid 0.02 -j 2", Kept::hashed},
    {"sub43_g5_frames.stl", kSub43 + " -g 5 --solid 0.02 --frame-width 0.002 -j 2", Kept::hashed},
    {"sub43_g4_ascii.stl", kSub43 + " -g 4 --solid 0.02 --ascii-stl -j 2", Kept::hashed},
    {"sub43_g5_frames.3mf", kSub43 + " -g 5 --solid 0.02 --frame-width 0.002 -j 2", Kept::hashed},
    {"crown_hall_prototype_1_frames.stl", kPrototype + " --solid 0.05 --frame-width 0.01 -j 2", Kept::hashed},
    {"crown_hall_prototype_1.3mf", kPrototype + " --base -0.2 -j 2", Kept::hashed},
    {"sub43_g5_cut_sheet.svg", kSub43 + " -g 5 --frame-width 0.002 --sheet-size 600x400", Kept::hashed, "--cut-sheet"},
    {"crown_hall_prototype_1_cut_sheet.svg", kPrototype + " --frame-width 0.01 --sheet-size 600x400", Kept::hashed,
     "--cut-sheet"},
    {"crown_hall_prototype_1_cut_sheet.dxf", kPrototype + " --frame-width 0.01 --sheet-size 600x400", Kept::hashed,
     "--cut-sheet"},
};

const std::string kManifest = "tests/golden/outputs.manifest";

bool updating() { return std::getenv("ANYGEO_UPDATE_GOLDEN") != nullptr; }

// 128 bits rather than 64, so that no regression can plausibly keep both size and hash.
__extension__ typedef unsigned __int128 Hash;

std::string fnv1a_128(const std::string& bytes) {
  const Hash prime = (Hash(1) << 88) | 0x13b;
  Hash h = (Hash(0x6c62272e07bb0142) << 64) | 0x62b821756295c58d;  // the offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= prime;
  }
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(h >> 64),
                static_cast<unsigned long long>(h));
  return hex;
}

// The table's `cpu ms` column and the summary's seconds and peak memory differ from run to run,
// and anygeo-run has no flag to leave them out: each is replaced by `~`, the table keeping its
// widths. Everything else in the output is compared.
std::string without_timing(const std::string& text) {
  static const std::regex summary(R"(, in [0-9.]+ s, peak memory [0-9]+ MB$)");
  std::istringstream in(text);
  std::string out;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.ends_with(" cpu ms")) {
      in_table = true;
    } else if (in_table && line.starts_with(" ")) {  // a row: g is right-aligned
      const std::size_t last = line.find_last_of(' ') + 1;
      line.replace(last, std::string::npos, std::string(line.size() - last - 1, ' ') + "~");
    } else {
      in_table = false;
      line = std::regex_replace(line, summary, ", in ~ s, peak memory ~ MB");
    }
    out += line + "\n";
  }
  return out;
}

std::string first_difference(const std::string& expected, const std::string& actual) {
  std::istringstream e(expected), a(actual);
  std::string le, la;
  for (int line = 1;; ++line) {
    const bool has_e = static_cast<bool>(std::getline(e, le)), has_a = static_cast<bool>(std::getline(a, la));
    if (!has_e && !has_a) return "they differ only in the last line's line break";
    if (!has_e || !has_a || le != la) {
      std::ostringstream s;
      s << "line " << line << " differs:\n  expected: " << (has_e ? le : "(end of the golden)")
        << "\n  actual:   " << (has_a ? la : "(end of the output)");
      return s.str();
    }
  }
}

struct ManifestLine {
  std::uintmax_t bytes;
  std::string hash;
};

std::map<std::string, ManifestLine> parse_manifest(const std::string& text) {
  std::map<std::string, ManifestLine> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    ManifestLine entry;
    if (fields >> name >> entry.bytes >> entry.hash) lines[name] = entry;
  }
  return lines;
}

std::string format_manifest(const std::map<std::string, ManifestLine>& lines) {
  std::ostringstream out;
  out << "# The outputs of tests/golden_outputs_test.cpp too large to keep whole, one line each:\n"
         "# name, size in bytes, FNV-1a 128-bit hash of the bytes. The command that makes each is in the\n"
         "# test. ANYGEO_UPDATE_GOLDEN=1 rewrites this file.\n";
  for (const Golden& g : kGoldens)
    if (auto it = lines.find(g.name); it != lines.end())
      out << std::left << std::setw(30) << g.name << std::right << std::setw(10) << it->second.bytes << "  "
          << it->second.hash << "\n";
  return out.str();
}

// Sets one line of the manifest. Each test is a process of its own under ctest, and two may
// update at once: the file is locked while it is read and rewritten.
void update_manifest(const std::string& name, const ManifestLine& entry) {
  const int fd = ::open(test::source_path(kManifest).c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0) << kManifest;
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  auto lines = parse_manifest(text);
  lines[name] = entry;
  text = format_manifest(lines);
  EXPECT_EQ(::ftruncate(fd, 0), 0);
  EXPECT_EQ(::pwrite(fd, text.data(), text.size(), 0), static_cast<ssize_t>(text.size()));
  ::close(fd);  // and with it the lock
}

class GoldenOutput : public testing::TestWithParam<Golden> {};

TEST_P(GoldenOutput, IsByteForByteTheSameAsBefore) {
  const Golden& golden = GetParam();
  test::TempDir dir("golden");
  std::string arguments = golden.arguments;
  if (golden.kept == Kept::hashed) arguments += " " + golden.output + " " + dir.path(golden.name);
  const std::string rerun = "cd " + std::string(ANYGEO_SOURCE_DIR) + " && " + ANYGEO_RUN + " " + arguments;
  std::string stdout_text;
  const int status = test::run_command("(" + rerun + " 2>" + dir.path("stderr") + ")", stdout_text);
  ASSERT_EQ(status, 0) << rerun << "\n" << stdout_text << test::read_text(dir.path("stderr"));

  if (golden.kept == Kept::whole) {
    const std::string actual = without_timing(stdout_text);
    const std::string path = test::source_path("tests/golden/" + golden.name);
    if (updating()) std::ofstream(path, std::ios::binary) << actual;
    const std::string expected = test::read_text(path);
    if (actual != expected)
      ADD_FAILURE() << "tests/golden/" << golden.name << " (" << rerun << "): " << first_difference(expected, actual);
    return;
  }
  const std::string bytes = test::read_text(dir.path(golden.name));
  const ManifestLine actual{bytes.size(), fnv1a_128(bytes)};
  if (updating()) update_manifest(golden.name, actual);
  const auto lines = parse_manifest(test::read_text(test::source_path(kManifest)));
  const auto expected = lines.find(golden.name);
  ASSERT_NE(expected, lines.end()) << kManifest << " has no line for " << golden.name
                                   << ": ANYGEO_UPDATE_GOLDEN=1 adds it";
  if (actual.bytes != expected->second.bytes || actual.hash != expected->second.hash)
    ADD_FAILURE() << golden.name << " (" << rerun << ") differs from " << kManifest
                  << ":\n  expected: " << expected->second.bytes << " bytes, fnv1a-128 " << expected->second.hash
                  << "\n  actual:   " << actual.bytes << " bytes, fnv1a-128 " << actual.hash;
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenOutput, testing::ValuesIn(kGoldens),
                         [](const testing::TestParamInfo<Golden>& info) {
                           std::string name = info.param.name;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(GoldenOutputs, TheManifestNamesOnlyOutputsThisTestMakes) {
  for (const auto& entry : parse_manifest(test::read_text(test::source_path(kManifest)))) {
    const std::string& name = entry.first;
    EXPECT_TRUE(std::any_of(kGoldens.begin(), kGoldens.end(), [&](const Golden& g) { return g.name == name; }))
        << kManifest << " has a line for " << name << ", which no golden makes";
  }
}

TEST(GoldenOutputs, TheTimingColumnAndTheSummarysTimesAreAllThatIsLeftOut) {
  const std::string stats =
      "  g        faces    cpu ms\n"
      "  0            1      0.00\n"
      "  1            5     12.39\n"
      "generation 1: 5 faces (4 triangles, 1 octagon), 20 corners, 16 nodes, in 0.044 s, peak memory 16 MB\n";
  EXPECT_EQ(without_timing(stats),
            "  g        faces    cpu ms\n"
            "  0            1         ~\n"
            "  1            5         ~\n"
            "generation 1: 5 faces (4 triangles, 1 octagon), 20 corners, 16 nodes, in ~ s, peak memory ~ MB\n");
}

}  // namespace
}  // namespace anygeo
