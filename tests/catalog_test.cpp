// The rule library and the seed's 43 subdivisions (rules/): every rule written once, every
// subdivision made of library rules, and the index (rules/README.md) saying what each file holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// The rule names of the seed's catalog: T1-T9, Q1-Q12, P1-P6, H1-H6, O1-O10.
std::vector<std::string> seed_rule_names() {
  std::vector<std::string> names;
  for (auto [letter, count] : std::vector<std::pair<char, int>>{{'T', 9}, {'Q', 12}, {'P', 6}, {'H', 6}, {'O', 10}})
    for (int i = 1; i <= count; ++i) names.push_back(letter + std::to_string(i));
  return names;
}

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct IndexRow {
  int number;
  std::string file;
  std::vector<std::string> rules;
  std::string exact;
};

std::vector<IndexRow> index_rows() {
  std::istringstream in(test::read_text(test::source_path("rules/README.md")));
  const std::regex row(
      R"(^\| (\d+) \| \[([a-z0-9_]+\.rules)\]\([a-z0-9_]+\.rules\) \| ([A-Z0-9, ]+) \| ([A-Za-z0-9, ]+) \|)");
  std::vector<IndexRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    IndexRow r{std::stoi(m[1]), m[2], {}, m[4]};
    std::istringstream names(m[3].str());
    for (std::string name; std::getline(names, name, ',');) r.rules.push_back(name.substr(name.find_first_not_of(' ')));
    rows.push_back(r);
  }
  return rows;
}

TEST(Catalog, EveryRuleTheSeedNamesIsWrittenOnceInItsOwnLibraryFile) {
  std::map<std::string, std::vector<std::string>> defined_in;
  const std::regex definition(R"(^rule ([A-Za-z0-9_]+) <)");
  for (const char* dir : {"rules", "examples"})
    for (const auto& entry : fs::recursive_directory_iterator(test::source_path(dir))) {
      if (entry.path().extension() != ".rules") continue;
      std::istringstream in(test::read_text(entry.path().string()));
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, definition))
          defined_in[m[1]].push_back(fs::relative(entry.path(), test::source_path("")).string());
      }
    }
  for (const std::string& name : seed_rule_names()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(defined_in[name], std::vector<std::string>{"rules/lib/" + lowercase(name) + ".rules"});
  }
  for (const auto& [name, files] : defined_in) EXPECT_EQ(files.size(), 1u) << name << " is defined more than once";
}

TEST(Catalog, TheIndexListsTheFortyThreeSubdivisionsWithTheRulesTheirFilesImportFromTheLibrary) {
  const std::vector<IndexRow> rows = index_rows();
  ASSERT_EQ(rows.size(), 43u);
  std::set<std::string> files;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const IndexRow& row = rows[i];
    SCOPED_TRACE(row.file);
    EXPECT_EQ(row.number, static_cast<int>(i) + 1);
    files.insert(row.file);
    const Subdivision s = test::compile_file("rules/" + row.file);
    std::vector<std::string> names;
    for (const RuleProgram& r : s.rules) {
      names.push_back(r.name);
      EXPECT_EQ(fs::relative(r.source_name, test::source_path("")).string(),
                "rules/lib/" + lowercase(r.name) + ".rules");
    }
    EXPECT_EQ(names, row.rules);
    // A file is named after its rules, quad rule first: q12_t9_p2_o10.rules is Q12, T9, P2, O10.
    std::string stem;
    for (const std::string& n : names) {
      if (!stem.empty()) stem += '_';
      stem += lowercase(n);
    }
    EXPECT_EQ(row.file.substr(0, stem.size()), stem);
  }
  EXPECT_EQ(files.size(), 43u) << "two subdivisions share a file";
  EXPECT_EQ(rows[42].file, "q12_t9_p2_o10.rules");
  EXPECT_EQ(rows[42].exact, "all");
}

TEST(Catalog, SubdivisionsThatTheSeedSaysShareARuleDifferOnlyInItsParameters) {
  for (auto [a, b] : std::vector<std::pair<int, int>>{{2, 4}, {10, 11}, {20, 21}, {20, 22}, {24, 25}, {24, 26}}) {
    const std::vector<IndexRow> rows = index_rows();
    SCOPED_TRACE(rows[a - 1].file + " and " + rows[b - 1].file);
    EXPECT_EQ(rows[a - 1].rules, rows[b - 1].rules);
    const auto first = test::run_generation(test::compile_file("rules/" + rows[a - 1].file), 2);
    const auto second = test::run_generation(test::compile_file("rules/" + rows[b - 1].file), 2);
    EXPECT_EQ(first.size(), second.size());
    EXPECT_NE(test::sorted(first), test::sorted(second));
  }
}

}  // namespace
}  // namespace anygeo
