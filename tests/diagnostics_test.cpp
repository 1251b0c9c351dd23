// One golden file per diagnostic: tests/diagnostics/NAME.rules is compiled and everything the
// compiler reports must equal tests/diagnostics/NAME.expected. The files they import are in
// tests/diagnostics/imports/. ANYGEO_UPDATE_GOLDEN=1 rewrites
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
    if (entry.path().extension() == ".rules" || entry.path().extension() == ".facade")
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class Diagnostic : public testing::TestWithParam<std::string> {};

TEST_P(Diagnostic, IsReportedExactlyAsTheGoldenFileSays) {
  const std::filesystem::path file = test::source_path("tests/diagnostics/" + GetParam());
  const std::string text = test::read_text(file.string());
  const auto reader = test::files_under("tests/diagnostics");
  const std::string actual = file.extension() == ".facade" ? test::facade_diagnostics_of(GetParam(), text, reader)
                                                           : test::diagnostics_of(GetParam(), text, {}, reader);
  const std::string expected = std::filesystem::path(file).replace_extension(".expected").string();
  if (std::getenv("ANYGEO_UPDATE_GOLDEN")) std::ofstream(expected, std::ios::binary) << actual;
  EXPECT_EQ(actual, test::read_text(expected));
}

INSTANTIATE_TEST_SUITE_P(Golden, Diagnostic, testing::ValuesIn(golden_cases()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

TEST(Diagnostics, AnUnknownCommandLineParameterIsAnErrorListingTheKnownOnes) {
  const std::string text = test::diagnostics_of("p.rules", "param w = 1\nrule T <A B C> { face A B C }", {{"v", 2.0f}});
  EXPECT_EQ(text, "p.rules: error: -D v: the file has no parameter 'v' (its parameters: w)\n");
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

TEST(HostileInput, ANulByteIsASyntaxErrorAtItsPlace) {
  const std::string text = test::diagnostics_of("nul.rules", std::string("rule T <A B C> {\n  face A B C\0\n}\n", 30));
  EXPECT_EQ(text.find("nul.rules:2:13: error: "), 0u) << text;
}

TEST(HostileInput, BytesThatAreNotUtf8AreASyntaxErrorAtTheirPlace) {
  const std::string text = test::diagnostics_of("latin1.rules", "rule T <A B C> {\n  node \xE9t\xE9 = mid(A, B)\n}\n");
  EXPECT_EQ(text.find("latin1.rules:2:8: error: expected a name"), 0u) << text;
}

TEST(HostileInput, ATenMegabyteLineIsQuotedAsAWindowAroundTheError) {
  std::string text = "param w = " + std::string(10'000'000, '1') + "x\nrule T <A B C> { face A B C }\n";
  const std::string out = test::diagnostics_of("long.rules", text);
  EXPECT_NE(out.find("long.rules:1:"), std::string::npos) << out.substr(0, 300);
  EXPECT_LT(out.size(), 1000u);  // not ten megabytes of diagnostics
}

TEST(HostileInput, CarriageReturnsAfterALongLinesErrorLeaveTheCaretAtItsEnd) {
  const std::string text = "param w = " + std::string(200, '1') + " +" + std::string(300, '\r');  // and no line break
  const std::string out = test::diagnostics_of("cr.rules", text);
  EXPECT_NE(out.find("cr.rules:1:"), std::string::npos) << out;
  EXPECT_NE(out.find("^"), std::string::npos) << out;
}

TEST(HostileInput, ThousandsOfErrorsAreAllReportedWithoutCrashing) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "rule T" + std::to_string(i) + " <A B> { face A B }\n";
  const std::string out = test::diagnostics_of("many.rules", text);
  EXPECT_NE(out.find("many.rules:5000:6: error: rule T4999 has 2 corners"), std::string::npos);
}

TEST(HostileInput, DeeplyNestedUnaryMinusesHitTheDepthLimitInsteadOfTheStack) {
  const std::string text = "param w = " + std::string(100000, '-') + "1\nrule T <A B C> { face A B C }\n";
  const std::string out = test::diagnostics_of("minus.rules", text);
  EXPECT_NE(out.find("nested too deeply"), std::string::npos) << out.substr(0, 300);
}

}  // namespace
}  // namespace anygeo
