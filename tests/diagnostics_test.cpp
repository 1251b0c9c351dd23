// One golden file per diagnostic: tests/diagnostics/NAME.rules is compiled and everything the
// compiler reports must equal tests/diagnostics/NAME.expected. ANYGEO_UPDATE_GOLDEN=1 rewrites
// the expected files (review the diff before committing).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support.hpp"

namespace anygeo {
namespace {

std::vector<std::string> golden_cases() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("tests/diagnostics")))
    if (entry.path().extension() == ".rules") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class Diagnostic : public testing::TestWithParam<std::string> {};

TEST_P(Diagnostic, IsReportedExactlyAsTheGoldenFileSays) {
  const std::string base = test::source_path("tests/diagnostics/" + GetParam());
  const std::string actual = test::diagnostics_of(GetParam() + ".rules", test::read_text(base + ".rules"));
  if (std::getenv("ANYGEO_UPDATE_GOLDEN")) std::ofstream(base + ".expected", std::ios::binary) << actual;
  EXPECT_EQ(actual, test::read_text(base + ".expected"));
}

INSTANTIATE_TEST_SUITE_P(Golden, Diagnostic, testing::ValuesIn(golden_cases()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(Diagnostics, AnUnknownCommandLineParameterIsAnErrorListingTheKnownOnes) {
  const std::string text = test::diagnostics_of("p.rules", "param w = 1\nrule T <A B C> { face A B C }", {{"v", 2.0f}});
  EXPECT_EQ(text, "p.rules: error: -D v: the file has no parameter 'v' (its parameters: w)\n");
}

}  // namespace
}  // namespace anygeo
