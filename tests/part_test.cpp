// Runs split across machines: `anygeo-run --part K/N` does a contiguous slice of the run's units
// of work, and anygeo-merge joins the parts into the file (and statistics) of the whole run.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/part_manifest.hpp"
#include "tests/support.hpp"

#ifndef ANYGEO_MERGE
#error "the tests need the path of anygeo-merge"
#endif

namespace anygeo {
namespace {

namespace fs = std::filesystem;

const std::string kSub43 = "rules/q12_t9_p2_o10.rules";

// Every face of every generation, in the order delivered, of part K/N (or of the whole run).
std::vector<test::CollectSink::Collected> part_faces(const Subdivision& s, int generations, RunPart part, int threads,
                                                     int units_per_task) {
  test::CollectSink sink;
  RunSettings settings;
  settings.generations = generations;
  settings.threads = threads;
  settings.units_per_task = units_per_task;
  settings.statistics = false;
  settings.part = part;
  run(make_program(s), settings, &sink);
  return sink.faces;
}

bool same(const std::vector<test::CollectSink::Collected>& a, const std::vector<test::CollectSink::Collected>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].generation != b[i].generation || a[i].record != b[i].record || a[i].rule != b[i].rule ||
        a[i].root != b[i].root)
      return false;
  return true;
}

TEST(PartSlices, AreContiguousCoverEveryUnitOnceAndDifferInSizeByOneAtMost) {
  for (std::uint64_t total : std::vector<std::uint64_t>{0, 1, 5, 172, 1000003, (std::uint64_t{1} << 62) + 7})
    for (int n : {1, 2, 3, 4, 7, 64}) {
      std::uint64_t next = 0;
      for (int k = 1; k <= n; ++k) {
        const PartSlice s = slice_of({k, n}, total);
        EXPECT_EQ(s.begin, next);
        EXPECT_LE(s.end - s.begin, total / static_cast<unsigned>(n) + 1);
        EXPECT_GE(s.end - s.begin, total / static_cast<unsigned>(n));
        next = s.end;
      }
      EXPECT_EQ(next, total);
    }
}

TEST(PartSlices, APartOutsideOneToNIsRefusedWithWhatIsWrong) {
  EXPECT_THROW(slice_of({0, 4}, 10), std::invalid_argument);
  EXPECT_THROW(slice_of({5, 4}, 10), std::invalid_argument);
  EXPECT_EQ(parse_part("3/4").index, 3);
  EXPECT_EQ(parse_part("3/4").count, 4);
  for (const char* bad : {"", "3", "3/", "/4", "0/4", "5/4", "1/0", "-1/4", "1/4x", "a/b", "1.5/4", "1 /4"}) {
    try {
      parse_part(bad);
      ADD_FAILURE() << bad << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
  try {
    parse_part("5/4");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "K must be 1 to 4: parts are numbered from 1");
  }
}

TEST(SplitRun, APartsFacesAreTheSameForOneThreadAndTwoAndAnyTaskSize) {
  const Subdivision s = test::compile_file(kSub43);
  for (int k = 1; k <= 3; ++k) {
    const auto reference = part_faces(s, 7, {k, 3}, 1, 1);
    EXPECT_FALSE(reference.empty());
    EXPECT_TRUE(same(part_faces(s, 7, {k, 3}, 2, 1), reference)) << k;
    EXPECT_TRUE(same(part_faces(s, 7, {k, 3}, 2, 5), reference)) << k;
  }
}

TEST(SplitRun, ThePartsFacesOneAfterAnotherAreTheWholeRunsAndEveryFaceIsInOnePart) {
  const Subdivision s = test::compile_file(kSub43);
  const auto whole = part_faces(s, 7, {1, 1}, 2, 1);
  for (int n : {2, 4, 5, 9}) {
    std::vector<test::CollectSink::Collected> joined, last;
    std::vector<test::FaceRecord> every;
    for (int k = 1; k <= n; ++k)
      for (const auto& f : part_faces(s, 7, {k, n}, 2, 3)) {
        if (f.generation == 7) joined.push_back(f);
        every.push_back(f.record);
      }
    for (const auto& f : whole)
      if (f.generation == 7) last.push_back(f);
    EXPECT_TRUE(same(joined, last)) << n << " parts";
    std::vector<test::FaceRecord> all;
    for (const auto& f : whole) all.push_back(f.record);
    EXPECT_EQ(test::sorted(every), test::sorted(all)) << n << " parts";
  }
}

TEST(SplitRun, ThePartsStatisticsAppendedAreTheWholeRunsBitForBit) {
  const Program program = make_program(test::compile_file(kSub43));
  RunSettings settings;
  settings.generations = 8;
  settings.threads = 2;
  const std::vector<GenerationStats> whole = run(program, settings).generations;
  for (int n : {3, 32, 40}) {
    std::vector<GenerationStats> merged(whole.size());
    for (int k = 1; k <= n; ++k) {
      settings.part = {k, n};
      append_stats(merged, run(program, settings).generations);
    }
    for (std::size_t g = 0; g < whole.size(); ++g) {
      SCOPED_TRACE(testing::Message() << n << " parts, generation " << g);
      EXPECT_EQ(merged[g].faces_by_size, whole[g].faces_by_size);
      EXPECT_EQ(merged[g].corners, whole[g].corners);
      EXPECT_EQ(merged[g].all_nodes, whole[g].all_nodes);
      EXPECT_EQ(merged[g].non_finite, whole[g].non_finite);
      for (auto [a, b] : {std::pair{merged[g].min_area, whole[g].min_area},
                          {merged[g].max_area, whole[g].max_area},
                          {merged[g].min_perimeter, whole[g].min_perimeter},
                          {merged[g].max_perimeter, whole[g].max_perimeter},
                          {merged[g].min_jaggedness, whole[g].min_jaggedness},
                          {merged[g].max_jaggedness, whole[g].max_jaggedness}})
        EXPECT_EQ(std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b));
    }
  }
}

TEST(SplitRun, WithFacesDroppedThePartsStatisticsStillAddUpToTheWholeRuns) {
  // Each triangle makes four and a quad, which --drop-unmatched drops: some units have no faces.
  const Program program = make_program(
      test::compile_text("start { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
                         "rule T <A B C> { node ab = mid(A, B)  node bc = mid(B, C)  node ca = mid(C, A)\n"
                         "  face A ab ca  face ab B bc  face ca bc C  face ab bc ca  face A ab bc ca }\n"));
  RunSettings settings;
  settings.generations = 9;
  settings.unmatched = Unmatched::drop;
  const std::vector<GenerationStats> whole = run(program, settings).generations;
  ASSERT_EQ(whole.back().faces_by_size[3], 262144u);
  std::vector<GenerationStats> merged(whole.size());
  for (int k = 1; k <= 6; ++k) {
    settings.part = {k, 6};
    settings.threads = 1 + k % 2;
    append_stats(merged, run(program, settings).generations);
  }
  for (std::size_t g = 0; g < whole.size(); ++g) {
    EXPECT_EQ(merged[g].faces_by_size, whole[g].faces_by_size) << g;
    EXPECT_EQ(merged[g].all_nodes, whole[g].all_nodes) << g;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(merged[g].min_area), std::bit_cast<std::uint32_t>(whole[g].min_area)) << g;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(merged[g].max_jaggedness),
              std::bit_cast<std::uint32_t>(whole[g].max_jaggedness))
        << g;
  }
}

TEST(PartManifest, ReadsBackExactlyNaNFoldsIncluded) {
  PartManifest m;
  m.index = 2;
  m.count = 3;
  m.first_unit = 4;
  m.end_unit = 8;
  m.units = 12;
  m.identity = "0123456789abcdef";
  m.file = "x.rules";
  m.run = "x.rules, generation 2";
  m.generation = 1;
  m.rule_names = {"Q4", "T3"};
  m.format = "dxf";
  m.comment = "anygeo x.rules generation 1";
  m.faces = 10;
  m.lines = 40;
  m.first_handle = 0x37;
  m.measured = true;
  m.seconds = 0.125;
  GenerationStats s;
  s.faces_by_size[4] = 1;
  s.all_nodes = 4;
  s.folds.min_area = {SeedFold<false>::Kind::constant, std::numeric_limits<float>::quiet_NaN()};
  s.folds.max_area = {SeedFold<true>::Kind::monotone, 0.1f};
  s.folds.min_perimeter = {SeedFold<false>::Kind::constant, 3.5f};
  s.non_finite_by_rule = {0, 2, 0};
  s.seconds = 1e-7;
  m.stats = {GenerationStats{}, s};
  const PartManifest back = parse_manifest(manifest_text(m), "m");
  EXPECT_EQ(manifest_text(back), manifest_text(m));
  EXPECT_TRUE(std::isnan(back.stats[1].min_area));
  EXPECT_EQ(back.stats[1].max_area, 0.1f);
  EXPECT_EQ(back.stats[1].min_perimeter, 3.5f);
  EXPECT_EQ(back.stats[1].max_perimeter, -100000.0f);  // no face: the seed's start
  EXPECT_EQ(back.stats[1].non_finite, 2u);
  EXPECT_EQ(back.stats[1].corners, 4u);
  EXPECT_THROW(parse_manifest("{\"anygeo_part\": 1}", "m"), std::runtime_error);
  EXPECT_THROW(parse_manifest("not json", "m"), std::runtime_error);
}

// anygeo-run in parts and anygeo-merge, as a shell would run them.
class SplitCli : public testing::Test {
 protected:
  int run(const std::string& arguments) { return test::run_command(std::string(ANYGEO_RUN) + " " + arguments, out); }
  int merge(const std::string& arguments) {
    return test::run_command(std::string(ANYGEO_MERGE) + " " + arguments, out);
  }
  std::string path(const std::string& name) const { return dir_.path(name); }
  // Runs `arguments` whole into whole.EXT and in `n` parts, and merges them into merged.EXT.
  void split(const std::string& arguments, const std::string& ext, int n) {
    ASSERT_EQ(run(arguments + " -j 2 -o " + path("whole." + ext)), 0) << out;
    std::string parts;
    for (int k = n; k >= 1; --k) {  // in any order
      const std::string part = path(fmt::format("part{}.{}", k, ext));
      ASSERT_EQ(run(fmt::format("{} -j {} --part {}/{} -o {}", arguments, 1 + k % 2, k, n, part)), 0) << out;
      ASSERT_TRUE(fs::exists(part + ".part")) << out;
      parts += " " + part;
    }
    ASSERT_EQ(merge(path("merged." + ext) + parts), 0) << out;
  }
  void expect_same(const std::string& a, const std::string& b) {
    ASSERT_TRUE(fs::exists(path(a)) && fs::exists(path(b)));
    EXPECT_EQ(test::read_text(path(a)), test::read_text(path(b))) << a << " and " << b << " differ";
  }
  // Crown Hall's generation 2 in two parts, EXT1.EXT and EXT2.EXT.
  std::vector<std::string> crown_hall_parts(const std::string& ext) {
    std::vector<std::string> parts;
    for (int k = 1; k <= 2; ++k) {
      parts.push_back(path(fmt::format("{}{}.{}", ext, k, ext)));
      EXPECT_EQ(run(fmt::format("{} -g 2 --part {}/2 -o {}", crown_hall(), k, parts.back())), 0) << out;
    }
    return parts;
  }
  std::string sub43() const { return test::source_path(kSub43); }
  std::string crown_hall() const {
    return test::source_path(kSub43) + " --start " + test::source_path("examples/crown-hall/building.obj");
  }
  std::string out;
  test::TempDir dir_{"parts"};
};

TEST_F(SplitCli, FourMergedPartsAreTheSingleRunsObjPlyAndDxfByteForByte) {
  split(sub43() + " -g 7", "obj", 4);
  expect_same("whole.obj", "merged.obj");
  EXPECT_NE(out.find("wrote " + path("merged.obj") + ": 190696 faces"), std::string::npos) << out;
  split(sub43() + " -g 7", "ply", 4);
  expect_same("whole.ply", "merged.ply");
  split(crown_hall() + " -g 1", "dxf", 4);
  expect_same("whole.dxf", "merged.dxf");
  split(crown_hall() + " -g 1 --no-outlines", "dxf", 3);
  expect_same("whole.dxf", "merged.dxf");
  split(crown_hall() + " -g 2", "ply", 7);
  expect_same("whole.ply", "merged.ply");
}

// Shells and frames, binary and ASCII: each part's facets are the single run's, in its order, and
// the merge says what the run says (its summary line and its warnings, the volume to the last bit).
TEST_F(SplitCli, StlPartsMergeIntoTheSingleRunsBytesAndReport) {
  const auto relabelled = [](std::string text, const std::string& file) {
    for (std::size_t at; (at = text.find(file)) != std::string::npos;) text.replace(at, file.size(), 1, 'X');
    return text;
  };
  const auto line_with = [](const std::string& text, const std::string& words) {
    const std::size_t at = text.find(words);
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  for (const char* shape : {" --solid 0.05 --frame-width 0.01 --ascii-stl", " --solid 0.02"}) {
    SCOPED_TRACE(shape);
    const std::string arguments = crown_hall() + " -g 2" + shape;
    split(arguments, "stl", 3);
    expect_same("whole.stl", "merged.stl");
    ASSERT_EQ(merge(path("merged.stl") + " " + path("part1.stl") + " " + path("part2.stl") + " " + path("part3.stl") +
                    " 2>&1"),
              0);
    const std::string merged = relabelled(out, path("merged.stl"));
    ASSERT_EQ(run(arguments + " -o " + path("said.stl") + " 2>&1"), 0) << out;
    const std::string whole = relabelled(out, path("said.stl"));
    for (const std::string words : {"wrote X: ", "shells have a wall"}) {
      EXPECT_NE(line_with(whole, words), "") << whole;
      EXPECT_EQ(line_with(merged, words), line_with(whole, words));
    }
    // The volume to the last bit, where the summary prints seven digits: the units' volumes added
    // in the file's order, as one part of the whole run adds them.
    ASSERT_EQ(run(arguments + " --part 1/1 -o " + path("single.stl")), 0) << out;
    const SolidReport one = merge_parts("", {path("single.stl")}).solid_report;
    const SolidReport three = merge_parts("", {path("part2.stl"), path("part3.stl"), path("part1.stl")}).solid_report;
    EXPECT_EQ(three.volume, one.volume);
    EXPECT_EQ(three.shells, one.shells);
    EXPECT_EQ(three.low, one.low);
    EXPECT_EQ(three.high, one.high);
  }
  // Shells of another thickness are another run's; a part cut short is damaged.
  const std::string other = path("other.stl");
  ASSERT_EQ(run(crown_hall() + " -g 2 --solid 0.03 --part 2/3 -o " + other), 0) << out;
  EXPECT_EQ(merge(path("m.stl") + " " + path("part1.stl") + " " + other + " " + path("part3.stl")), 1);
  EXPECT_NE(out.find("(the output's format or settings differs)"), std::string::npos) << out;
  fs::resize_file(path("part2.stl"), fs::file_size(path("part2.stl")) - 50);
  EXPECT_EQ(merge(path("m.stl") + " " + path("part1.stl") + " " + path("part2.stl") + " " + path("part3.stl")), 1);
  EXPECT_NE(out.find("part2.stl: its header or size is not its manifest's"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("m.stl")));
}

// Parts on one file system (a node's local /dev/shm) merged into a file on another: the kernel's
// copy between the two falls back to reading and writing, and the bytes are the same.
TEST_F(SplitCli, PartsOnAnotherFileSystemMergeToTheSingleRunsPlyByteForByte) {
  if (!fs::is_directory("/dev/shm")) GTEST_SKIP() << "no /dev/shm on this machine";
  const test::TempDir shm{"parts-shm", "/dev/shm"};
  ASSERT_EQ(run(sub43() + " -g 7 -o " + path("whole.ply")), 0) << out;
  std::string parts;
  for (int k = 1; k <= 3; ++k) {
    const std::string part = shm.path(fmt::format("part{}.ply", k));
    ASSERT_EQ(run(fmt::format("{} -g 7 --part {}/3 -o {}", sub43(), k, part)), 0) << out;
    parts += " " + part;
  }
  ASSERT_EQ(merge(path("merged.ply") + parts), 0) << out;
  expect_same("whole.ply", "merged.ply");
}

TEST_F(SplitCli, UnweldedPartsMergeToTheSingleRunsObjAndPlyByteForByte) {
  for (const char* ext : {"obj", "ply"}) {
    split(sub43() + " -g 7 --weld none", ext, 4);
    expect_same(std::string("whole.") + ext, std::string("merged.") + ext);
    EXPECT_NE(out.find("190696 faces, 707144 vertices"), std::string::npos) << out;  // a vertex per corner
  }
  ASSERT_EQ(run(sub43() + " -g 7 --part 1/2 -o " + path("unit.obj")), 0) << out;
  ASSERT_EQ(run(sub43() + " -g 7 --part 2/2 --weld none -o " + path("none.obj")), 0) << out;
  EXPECT_EQ(merge(path("mixed.obj") + " " + path("unit.obj") + " " + path("none.obj")), 1);
  EXPECT_FALSE(fs::exists(path("mixed.obj")));
}

TEST_F(SplitCli, MorePartsThanUnitsLeavesSomePartsEmptyAndStillMerges) {
  for (const char* ext : {"obj", "ply", "dxf"}) {
    split(sub43() + " -g 3", ext, 3);  // one unit: the start face
    expect_same(std::string("whole.") + ext, std::string("merged.") + ext);
  }
}

TEST_F(SplitCli, MergedStatsDocumentsAreTheSingleRunsFigures) {
  ASSERT_EQ(run(sub43() + " -g 8 -j 2 --stats --format json"), 0) << out;
  nlohmann::json whole = nlohmann::json::parse(out);
  std::string parts;
  for (int k = 1; k <= 4; ++k) {
    ASSERT_EQ(run(fmt::format("{} -g 8 -j 1 --stats --format json --part {}/4", sub43(), k)), 0) << out;
    const std::string part = path(fmt::format("stats{}.json", k));
    std::ofstream(part) << out;
    parts += " " + part;
  }
  ASSERT_EQ(merge(path("merged.json") + parts), 0) << out;
  nlohmann::json merged = nlohmann::json::parse(test::read_text(path("merged.json")));
  for (nlohmann::json* d : {&whole, &merged}) {
    for (auto& g : (*d)["generations"]) g.erase("cpu_ms");
    (*d)["summary"].erase("seconds");
    (*d)["summary"].erase("peak_memory_mb");
  }
  EXPECT_EQ(merged, whole);
}

TEST_F(SplitCli, MergingPartFilesWithStatsPrintsTheSingleRunsTable) {
  ASSERT_EQ(run(sub43() + " -g 6 -j 2 --stats"), 0) << out;
  const std::string table = out.substr(0, out.find("generation 6:"));
  const auto without_times = [](std::string text) {  // the last column, cpu ms, is the machine's
    std::string kept;
    for (std::size_t at = 0; at < text.size();) {
      const std::size_t end = text.find('\n', at);
      const std::string line = text.substr(at, end - at);
      kept += line.substr(0, line.find_last_not_of(' ', line.find_last_of(' '))) + "\n";
      at = end + 1;
    }
    return kept;
  };
  std::string parts;
  for (int k = 1; k <= 2; ++k) {
    ASSERT_EQ(run(fmt::format("{} -g 6 --stats --part {}/2 -o {}", sub43(), k, path(fmt::format("p{}.ply", k)))), 0);
    parts += ' ';
    parts += path(fmt::format("p{}.ply", k));
  }
  ASSERT_EQ(merge("--stats " + path("m.ply") + parts), 0) << out;
  EXPECT_EQ(without_times(out.substr(0, out.find("wrote"))), without_times(table));
}

TEST_F(SplitCli, PartsOfDifferentRunsAreRefused) {
  const std::string a = path("a.ply"), b = path("b.ply");
  ASSERT_EQ(run(sub43() + " -g 5 --part 1/2 -o " + a), 0) << out;
  ASSERT_EQ(run(sub43() + " -g 5 --part 2/2 -D w1=0.6 -o " + b), 0) << out;
  EXPECT_EQ(merge(path("m.ply") + " " + a + " " + b), 1);
  EXPECT_NE(out.find("are parts of different runs"), std::string::npos) << out;
  EXPECT_NE(out.find("-D w1=0.6"), std::string::npos) << out;
  ASSERT_EQ(run(sub43() + " -g 4 --part 2/2 -o " + b), 0) << out;
  EXPECT_EQ(merge(path("m.ply") + " " + a + " " + b), 1);
  EXPECT_NE(out.find("generation 5 against"), std::string::npos) << out;
  ASSERT_EQ(run(sub43() + " -g 5 --part 2/3 -o " + b), 0) << out;
  EXPECT_EQ(merge(path("m.ply") + " " + a + " " + b), 1);
  EXPECT_NE(out.find("the number of parts differs"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(path("m.ply")));
}

TEST_F(SplitCli, AMissingARepeatedOrAStrayPartIsRefusedAndNothingIsWritten) {
  std::vector<std::string> parts;
  for (int k = 1; k <= 3; ++k) {
    parts.push_back(path(fmt::format("p{}.obj", k)));
    ASSERT_EQ(run(fmt::format("{} -g 4 --part {}/3 -o {}", sub43(), k, parts.back())), 0) << out;
  }
  const std::string merged = path("m.obj");
  EXPECT_EQ(merge(merged + " " + parts[0] + " " + parts[2]), 1);
  EXPECT_NE(out.find("part 2/3 is missing"), std::string::npos) << out;
  EXPECT_EQ(merge(merged + " " + parts[0]), 1);
  EXPECT_NE(out.find("parts 2/3, 3/3 are missing"), std::string::npos) << out;
  EXPECT_EQ(merge(merged + " " + parts[0] + " " + parts[1] + " " + parts[1] + " " + parts[2]), 1);
  EXPECT_NE(out.find("are both part 2/3"), std::string::npos) << out;
  EXPECT_EQ(merge(merged + " " + parts[0] + " " + parts[1] + " " + path("none.obj")), 1);
  EXPECT_NE(out.find("none.obj.part: no such manifest"), std::string::npos) << out;
  EXPECT_EQ(merge(path("m.ply") + " " + parts[0] + " " + parts[1] + " " + parts[2]), 1);
  EXPECT_NE(out.find("is a .obj, not the .ply"), std::string::npos) << out;
  // A part's file cut short is found out, and the merge leaves nothing behind.
  fs::resize_file(parts[2], fs::file_size(parts[2]) - 3);
  EXPECT_EQ(merge(merged + " " + parts[0] + " " + parts[1] + " " + parts[2]), 1);
  EXPECT_NE(out.find("is it the file its manifest describes?"), std::string::npos) << out;
  for (const auto& entry : fs::directory_iterator(path("")))
    EXPECT_EQ(entry.path().string().find("m."), std::string::npos) << entry.path();
}

// Parts whose files or manifests were changed, mixed up or written by something else: each one
// error naming what is wrong, and no merged file.
TEST_F(SplitCli, ADamagedOrForeignPartOrManifestIsOneErrorNamingItAndNothingIsWritten) {
  std::vector<std::string> parts;
  std::string all;
  for (int k = 1; k <= 4; ++k) {
    parts.push_back(path(fmt::format("p{}.obj", k)));
    ASSERT_EQ(run(fmt::format("{} -g 7 --part {}/4 -o {}", sub43(), k, parts.back())), 0) << out;
    all += " " + parts.back();
  }
  const std::string merged = path("m.obj");
  const auto refused = [&](const std::string& arguments, const std::string& message) {
    EXPECT_NE(merge(arguments), 0) << arguments;
    EXPECT_NE(out.find(message), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(fs::exists(merged));
  };
  refused(path("m.glb") + all, "m.glb: parts merge into .obj, .ply, .dxf or .stl");
  refused("--format json " + merged + all, "--format json is for --stats");
  const auto edited = [&](int k, const std::string& from, const std::string& to) {
    const std::string manifest = parts[k - 1] + ".part";
    std::string text = test::read_text(manifest);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << text;
    std::ofstream(manifest, std::ios::binary) << text.replace(at, from.size(), to);
    return text;
  };
  const std::string kept = test::read_text(parts[3] + ".part");
  edited(4, "\"index\":4", "\"index\":5");
  refused(merged + all, "p4.obj: part 5/4 is no part of 4");
  edited(4, "\"anygeo_part\":", "\"anygeo_part\":99,\"was\":");
  refused(merged + all, "p4.obj.part: a part manifest of another version of anygeo");
  std::ofstream(parts[3] + ".part") << "not json";
  refused(merged + all, "p4.obj.part: not a part manifest of anygeo-run --part");
  std::ofstream(parts[3] + ".part", std::ios::binary) << kept;
  std::ofstream(parts[3], std::ios::app) << "f 1 2 3\n";
  refused(merged + all, "p4.obj: it has");
  const std::string other = path("q2.obj");
  ASSERT_EQ(run(fmt::format("{} -g 7 --part 2/3 -o {}", sub43(), other)), 0) << out;
  refused(merged + " " + parts[0] + " " + other, "are parts of different runs (the number of parts differs)");
}

// Each format's part files edited after they were written, and manifests that disagree: one error
// each, naming the part, and no merged file.
TEST_F(SplitCli, EachFormatsPartsAreCheckedRecordByRecordAndTheirManifestsAgainstEachOther) {
  const auto refused = [&](const std::vector<std::string>& parts, const std::string& message) {
    SCOPED_TRACE(message);
    const std::string merged = path("merged." + parts[0].substr(parts[0].rfind('.') + 1));
    EXPECT_NE(merge(merged + " " + parts[0] + " " + parts[1]), 0) << message;
    EXPECT_NE(out.find(message), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(merged)) << message;
  };
  // Part 2 with `from` (its first after the first `after`) replaced by `to`, refused with
  // `message`; then restored.
  const auto edited = [&](const std::vector<std::string>& parts, const std::string& after, const std::string& from,
                          const std::string& to, const std::string& message) {
    const std::string kept = test::read_text(parts[1]);
    std::string text = kept;
    const std::size_t at = text.find(from, after.empty() ? 0 : text.find(after) + after.size());
    ASSERT_NE(at, std::string::npos) << from;
    std::ofstream(parts[1], std::ios::binary) << text.replace(at, from.size(), to);
    refused(parts, message);
    std::ofstream(parts[1], std::ios::binary) << kept;
  };
  const std::vector<std::string> obj = crown_hall_parts("obj");
  edited(obj, "", "anygeo", "anyge0", "obj2.obj: it does not open with the run's comment; is it the file");
  edited(obj, "\nf ", "\nf ", "\nf x", "obj2.obj: a face line is not 'f' and vertex numbers");
  edited(obj, "\nf ", "\n", " \n", "obj2.obj: a face line is not 'f' and vertex numbers");
  edited(obj, "\nf ", "\nf ", "\nf 123456789012345678901 ", "obj2.obj: a face line is not 'f' and vertex numbers");
  std::string many = "\nf";
  for (int i = 0; i < 3000; ++i) many += " 1";
  edited(obj, "\nf ", "\nf", many, "obj2.obj: a face line is too long");
  edited(obj, "\nf ", "\nf ", "\nv 0 0 0\nf ", "obj2.obj: it has");
  ASSERT_EQ(merge(path("merged.obj") + " " + obj[0] + " " + obj[1]), 0) << out;  // restored, they merge
  fs::remove(path("merged.obj"));

  const std::vector<std::string> ply = crown_hall_parts("ply");
  edited(ply, "", "element face", "element fact", "ply2.ply: its header is not the run's");
  const std::string whole = test::read_text(ply[1]);
  fs::resize_file(ply[1], whole.find("end_header") + 20);
  refused(ply, "ply2.ply: it ends early");
  std::ofstream(ply[1], std::ios::binary) << whole.substr(0, whole.size() - 3);
  refused(ply, "ply2.ply: its last record is cut off");
  std::ofstream(ply[1], std::ios::binary) << whole;

  const std::vector<std::string> dxf = crown_hall_parts("dxf");
  edited(dxf, "ENTITIES", "\n  0\n", "\n  O\n", "dxf2.dxf: a DXF group code is not a number");
  edited(dxf, "", "ENTITIES", "ENTITIEZ", "dxf2.dxf: it has no whole ENTITIES section");
  const std::string drawing = test::read_text(dxf[1]);
  std::ofstream(dxf[1], std::ios::binary) << drawing << "  0\n";
  refused(dxf, "dxf2.dxf: its last group has no value");
  std::ofstream(dxf[1], std::ios::binary) << drawing;
  ASSERT_EQ(merge(path("merged.dxf") + " " + dxf[0] + " " + dxf[1]), 0) << out;
  fs::remove(path("merged.dxf"));

  // Manifests edited: what each part says of the run must be what the others say.
  const auto with_manifest = [&](const std::string& part, const auto& change, const std::string& message) {
    PartManifest m = read_manifest(part);
    const PartManifest kept = m;
    change(m);
    write_manifest(part, m);
    refused(ply, message);
    write_manifest(part, kept);
  };
  with_manifest(
      ply[1], [](PartManifest& m) { m.measured = !m.measured; }, "(--stats differs)");
  with_manifest(
      ply[1], [](PartManifest& m) { m.outlines = !m.outlines; }, "(the output's format or settings differs)");
  with_manifest(
      ply[1], [](PartManifest& m) { m.materials = {"glass"}; }, "(the rules, their parameters");
  with_manifest(
      ply[1], [](PartManifest& m) { m.first_unit += 1; }, "their units of work do not follow on");
  with_manifest(
      ply[1], [](PartManifest& m) { m.vertices = 1u << 31; },
      "vertices are more than a PLY file's int32 indices can number");
  with_manifest(
      ply[0], [](PartManifest& m) { m.index = 0; }, "ply1.ply: part 0/2 is no part of 2");
  PartManifest global = read_manifest(ply[0]);
  global.weld = Weld::global;
  write_manifest(ply[0], global);
  with_manifest(
      ply[1], [](PartManifest& m) { m.weld = Weld::global; },
      "parts weld per unit or not at all: these were welded globally");
}

// What a part holds is counted as it is copied, and must be what its manifest says; the manifests
// must agree on the run, and the output be a file of the parts' format.
TEST_F(SplitCli, APartsFileMustHoldWhatItsManifestCountsAndTheOutputBeOfThePartsFormat) {
  const auto refused = [&](const std::string& merged, const std::vector<std::string>& parts,
                           const std::string& message) {
    SCOPED_TRACE(message);
    EXPECT_NE(merge(merged + " " + parts[0] + " " + parts[1]), 0);
    EXPECT_NE(out.find(message), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(merged));
  };
  const auto with_manifest = [&](const std::vector<std::string>& parts, const std::string& merged, const auto& change,
                                 const std::string& message) {
    PartManifest m = read_manifest(parts[1]);
    const PartManifest kept = m;
    change(m);
    write_manifest(parts[1], m);
    refused(merged, parts, message);
    write_manifest(parts[1], kept);
  };
  const std::vector<std::string> ply = crown_hall_parts("ply"), dxf = crown_hall_parts("dxf");
  {  // the header and the manifest both say one face more than the records hold
    const std::string kept = test::read_text(ply[1]);
    const PartManifest second = read_manifest(ply[1]);
    const std::string element = fmt::format("element face {}\n", second.faces);
    std::string text = kept;
    ASSERT_NE(text.find(element), std::string::npos);
    std::ofstream(ply[1], std::ios::binary)
        << text.replace(text.find(element), element.size(), fmt::format("element face {}\n", second.faces + 1));
    with_manifest(
        ply, path("m.ply"), [](PartManifest& m) { m.faces += 1; },
        fmt::format("ply2.ply: it has {} faces, its manifest {}", second.faces, second.faces + 1));
    std::ofstream(ply[1], std::ios::binary) << kept;
  }
  const PartManifest drawing = read_manifest(dxf[1]);
  with_manifest(
      dxf, path("m.dxf"), [](PartManifest& m) { m.faces += 1; },
      fmt::format("dxf2.dxf: it has {} entities, its manifest {}", drawing.faces + drawing.lines,
                  drawing.faces + drawing.lines + 1));
  with_manifest(
      ply, path("m.ply"), [](PartManifest& m) { m.count = 3; }, "(the number of parts differs)");
  with_manifest(
      ply, path("m.ply"), [](PartManifest& m) { m.generation += 1; }, "(the rules, their parameters");
  with_manifest(
      ply, path("m.ply"), [](PartManifest& m) { m.comment += " again"; }, "(the output's format or settings differs)");
  with_manifest(
      ply, path("m.ply"), [](PartManifest& m) { m.index = 1; }, "ply1.ply and " + ply[1] + " are both part 1/2");

  refused(path("merged"), ply, "merged: parts merge into .obj, .ply, .dxf or .stl");
  refused(path("a.d/merged"), ply, "a.d/merged: parts merge into .obj, .ply, .dxf or .stl");
  refused(path("merged.obj"), ply, "ply1.ply is a .ply, not the .obj of " + path("merged.obj"));

  const std::string kept = test::read_text(ply[1]);
  fs::remove(ply[1]);
  refused(path("m.ply"), ply, "ply2.ply: cannot read it: No such file or directory");
  std::ofstream(ply[1], std::ios::binary) << kept;
  EXPECT_EQ(merge(path("m.ply") + " " + ply[0] + " " + ply[1]), 0) << out;  // restored, they merge
}

TEST_F(SplitCli, PartIsRefusedWhereItCannotMerge) {
  EXPECT_EQ(run(sub43() + " -g 3 --part 1/2 -o " + path("a.png")), 2);
  EXPECT_NE(out.find("parts of pictures, glTF scenes and 3MF packages do not merge"), std::string::npos) << out;
  EXPECT_EQ(run(sub43() + " -g 3 --part 1/2 --solid 1 -o " + path("a.3mf")), 2);
  EXPECT_FALSE(fs::exists(path("a.3mf")));
  EXPECT_EQ(run(sub43() + " -g 3 --part 1/2"), 2);
  EXPECT_EQ(run(sub43() + " -g 3 --part 1/2 --weld global -o " + path("a.obj")), 2);
  EXPECT_EQ(run(sub43() + " -g 3 --part 3/2 -o " + path("a.obj")), 2);
  EXPECT_NE(out.find("--part 3/2: K must be 1 to 2"), std::string::npos) << out;
  EXPECT_EQ(run(sub43() + " -g 3 --part 1/2 --count"), 2);
  EXPECT_EQ(run(test::source_path("examples/crown-hall/building.facade") + " --part 1/2 -o " + path("a.obj")), 2);
  EXPECT_NE(out.find("not a facade's"), std::string::npos) << out;
}

TEST_F(SplitCli, ASweepsPartsWriteTheirSlicesOfTheVariants) {
  const std::string q10 = test::source_path("rules/lib/q10.rules");
  ASSERT_EQ(run(q10 + " -g 2 --sweep u=0.3:0.7:5 --part 1/2 -o '" + path("{u}.obj") + "'"), 0) << out;
  EXPECT_TRUE(fs::exists(path("0.3.obj")) && fs::exists(path("0.4.obj")));
  EXPECT_FALSE(fs::exists(path("0.5.obj")));
  ASSERT_EQ(run(q10 + " -g 2 --sweep u=0.3:0.7:5 --part 2/2 -o '" + path("{u}.obj") + "'"), 0) << out;
  for (const char* u : {"0.5", "0.6", "0.7"}) EXPECT_TRUE(fs::exists(path(std::string(u) + ".obj"))) << u;
  EXPECT_EQ(run(q10 + " -g 2 --sweep u=0.3:0.7:5 --part 2/2 -o " + path("sheet.png")), 2);
}

}  // namespace
}  // namespace anygeo
