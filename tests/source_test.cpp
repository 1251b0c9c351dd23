// What the compiler reads before any rule: a source's lines as the diagnostics quote them, a rule
// file read whole or refused with the reason, the names of face sizes, and numbers read whole.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "program/bytecode.hpp"
#include "program/parse_number.hpp"
#include "program/source.hpp"

namespace anygeo {
namespace {

std::string error_of(const std::string& path) {
  try {
    read_rule_text(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Source, ALineIsQuotedWithoutItsLineBreakAndALineThatIsNotThereIsEmpty) {
  const Source source("walls.rules", "\xEF\xBB\xBFrule T9 {\r\n  shift 0.1\n}");
  EXPECT_EQ(source.text(), "rule T9 {\r\n  shift 0.1\n}");  // the byte-order mark Windows' editors add is gone
  EXPECT_EQ(source.line(1), "rule T9 {");
  EXPECT_EQ(source.line(2), "  shift 0.1");
  EXPECT_EQ(source.line(3), "}");
  EXPECT_EQ(source.line(0), "");
  EXPECT_EQ(source.line(4), "");
  EXPECT_EQ(Source("empty.rules", "").line(1), "");
  EXPECT_EQ(source.resolve("../catalog/t9.rules"), "../catalog/t9.rules");
  EXPECT_EQ(Source("designs/walls.rules", "").resolve("../catalog/t9.rules"), "catalog/t9.rules");
}

TEST(Source, ARuleFileThatIsADirectoryMissingOrUnreadableIsRefusedWithItsReason) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "anygeo-source-test";
  std::filesystem::create_directories(folder);
  EXPECT_EQ(error_of(folder.string()), folder.string() + ": cannot read: it is a directory");
  EXPECT_EQ(error_of((folder / "missing.rules").string()),
            (folder / "missing.rules").string() + ": cannot open: No such file or directory");
  // A file that opens but whose first read fails (EIO: the process's own memory at address 0).
  EXPECT_EQ(error_of("/proc/self/mem"), "/proc/self/mem: cannot read: Input/output error");
  std::ofstream(folder / "t.rules") << "rule T9 {}\n";
  EXPECT_EQ(read_rule_text((folder / "t.rules").string()), "rule T9 {}\n");
  std::filesystem::remove_all(folder);
}

TEST(FaceSizes, SizesUpToEightHaveTheirOwnNamesAndTheRestAreNGonsReadBackFromEitherSpelling) {
  EXPECT_EQ(size_name(3, 1), "triangle");
  EXPECT_EQ(size_name(8, 2), "octagons");
  EXPECT_EQ(size_name(9, 1), "9-gon");
  EXPECT_EQ(size_name(64, 0), "64-gons");
  EXPECT_EQ(size_abbreviation(5), "pent");
  EXPECT_EQ(size_abbreviation(12), "12-gon");
  EXPECT_EQ(size_of_name("hexagon"), 6);
  EXPECT_EQ(size_of_name("12-gon"), 12);
  EXPECT_EQ(size_of_name("4-gon"), 4);  // a size with a name may be written either way
  EXPECT_EQ(size_of_name("64-gon"), kMaxFaceSize);
  for (const char* word : {"65-gon", "2-gon", "0-gon", "-gon", "x-gon", "12-gons", "9-gonal", "gon", "hexagons", ""})
    EXPECT_EQ(size_of_name(word), std::nullopt) << word;
}

TEST(Subdivision, ASizeNoFaceCanHaveHasNoRule) {
  Subdivision s;
  EXPECT_EQ(s.rule(-1), nullptr);
  EXPECT_EQ(s.rule(kMaxFaceSize + 1), nullptr);
  EXPECT_EQ(s.rule(4), nullptr);  // no rule for quads
  EXPECT_EQ(s.materials, std::vector<std::string>{""});
}

TEST(ParseNumber, ANumberIsTheWholeTextOrNothing) {
  EXPECT_EQ(parse_number<int>("42"), 42);
  EXPECT_EQ(parse_number<int>("-7"), -7);
  for (const char* text : {"", "4 2", "42x", "+42", " 42", "4.2", "99999999999"})
    EXPECT_EQ(parse_number<int>(text), std::nullopt) << text;
  EXPECT_EQ(parse_number<std::uint64_t>("18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(parse_number<std::uint64_t>("18446744073709551616"), std::nullopt);
  EXPECT_EQ(parse_number<std::uint64_t>("-1"), std::nullopt);
  EXPECT_EQ(parse_number<float>("0.1"), 0.1f);
  EXPECT_EQ(parse_number<float>("1e-3"), 1e-3f);
  EXPECT_EQ(parse_number<float>("0e999"), 0.0f);  // zero spelt large is still zero
  for (const char* text : {"1e39", "1e-50", "0.1.", "", "e5", "0x10"})
    EXPECT_EQ(parse_number<float>(text), std::nullopt) << text;
  EXPECT_EQ(parse_number<double>("inf"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(parse_number<double>("1e309"), std::nullopt);
}

}  // namespace
}  // namespace anygeo
