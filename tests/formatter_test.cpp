// The layout of rule files (anygeo::format_rule_text, anygeo-fmt): a messy file against its golden
// layout; every rule file of the repository laid out twice as once, its comments where they were,
// and, where it compiles, its bytecode unchanged; a file that does not parse refused; and the
// command line's --check, writing in place and stdin. ANYGEO_UPDATE_GOLDEN=1 rewrites the golden.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "api/anygeo.hpp"
#include "compiler/formatter.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// Every .rules file of the catalog, the examples and the tests, by path.
std::vector<std::string> repository_rule_files() {
  std::vector<std::string> out;
  for (const char* folder : {"rules", "examples", "tests"})
    for (const auto& e : fs::recursive_directory_iterator(test::source_path(folder)))
      if (e.is_regular_file() && e.path().extension() == ".rules") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string laid_out(const std::string& path, const std::string& text) {
  const Formatting f = format_rule_text(path, text);
  if (!f.text) ADD_FAILURE() << path << " was not laid out:\n" << f.diagnostics_text;
  return f.text.value_or(text);
}

// The bytecode without its source lines, which a layout may move.
std::string bytecode_of(const std::string& path, const std::string& text) {
  const Compilation<Program> compiled = compile_text(path, text);
  if (!compiled.value) return "";
  static const std::regex lines(R"re((\.rules:\d+)|(\[\s*\d+\]))re");
  return std::regex_replace(disassemble(*compiled.value), lines, "");
}

TEST(Formatter, AMessyFileComesOutInTheOneLayout) {
  const std::string path = test::source_path("tests/format/messy.rules");
  const std::string expected = test::source_path("tests/format/messy.expected");
  const std::string actual = laid_out(path, test::read_text(path));
  if (std::getenv("ANYGEO_UPDATE_GOLDEN")) std::ofstream(expected, std::ios::binary) << actual;
  EXPECT_EQ(actual, test::read_text(expected));
  EXPECT_EQ(bytecode_of(path, actual), bytecode_of(path, test::read_text(path)));
}

TEST(Formatter, EveryRuleFileOfTheRepositoryLaidOutTwiceIsLaidOutAsOnce) {
  std::size_t laid = 0;
  for (const std::string& path : repository_rule_files()) {
    const Formatting once = format_rule_text(path, test::read_text(path));
    if (!once.text) continue;  // a test of syntax errors
    ++laid;
    EXPECT_EQ(laid_out(path, *once.text), *once.text) << path;
  }
  EXPECT_GT(laid, 150u);
}

TEST(Formatter, EveryCommentComesOutWholeInOrderAndStillAtTheEndOfALineOrOnOneOfItsOwn) {
  using Kind = LayoutToken::Kind;
  for (const std::string& path : repository_rule_files()) {
    const std::string text = test::read_text(path);
    const Formatting f = format_rule_text(path, text);
    if (!f.text) continue;
    // Each comment, and whether code comes before it on its line.
    const auto comments = [](const std::string& t) {
      std::vector<std::pair<std::string, bool>> out;
      std::size_t code_line = 0;
      for (const LayoutToken& token : layout_tokens(t)) {
        if (token.kind == Kind::comment)
          out.emplace_back(token.text, token.line == code_line);
        else
          code_line = token.line;
      }
      return out;
    };
    EXPECT_EQ(comments(*f.text), comments(text)) << path;
  }
}

TEST(Formatter, TheBytecodeOfEveryFileThatCompilesIsTheSameAfterItsLayout) {
  std::size_t compared = 0;
  for (const std::string& path : repository_rule_files()) {
    const std::string text = test::read_text(path);
    const std::string before = bytecode_of(path, text);
    if (before.empty()) continue;
    ++compared;
    EXPECT_EQ(bytecode_of(path, laid_out(path, text)), before) << path;
  }
  EXPECT_GT(compared, 100u);
}

TEST(Formatter, OneLineBlocksStayOnOneLineAndInOthersEachStatementBeginsALine) {
  EXPECT_EQ(laid_out("t.rules", "rule T <A B C> {  node m = mid(A, B)   face A m C face m B C }\n"),
            "rule T <A B C> { node m = mid(A, B) face A m C face m B C }\n");
  EXPECT_EQ(laid_out("t.rules", "rule T <A B C> { node m = mid(A, B) face A m C\n face m B C }\n"),
            "rule T <A B C> {\n  node m = mid(A, B)\n  face A m C\n  face m B C\n}\n");
  EXPECT_EQ(laid_out("t.rules", "rule F <P...> {\n  node c = centroid(P...)\n  for i { face P[i] P[i + 1] c }\n}\n"),
            "rule F <P...> {\n  node c = centroid(P...)\n  for i { face P[i] P[i+1] c }\n}\n");
  EXPECT_EQ(laid_out("t.rules", "param a = 1 param b = -a\n\n\n\nrule T <A B C> { face A B C }"),
            "param a = 1\nparam b = -a\n\nrule T <A B C> { face A B C }\n");
}

TEST(Formatter, AFileThatDoesNotParseIsNotLaidOutAndItsErrorsSayWhy) {
  const Formatting f = format_rule_text("broken.rules", "rule T <A B C> { face A B C\n");
  EXPECT_FALSE(f.text);
  ASSERT_FALSE(f.diagnostics.empty());
  EXPECT_EQ(f.diagnostics[0].at.file, "broken.rules");
  EXPECT_NE(f.diagnostics_text.find("broken.rules:"), std::string::npos) << f.diagnostics_text;
}

TEST(FormatterCommand, CheckListsTheFilesOutOfTheLayoutWritingPutsThemInItAndStdinGoesToStdout) {
  const test::TempDir dir("anygeo-fmt");
  const std::string messy = dir.path("messy.rules"), tidy = dir.path("tidy.rules");
  const std::string folder = fs::path(messy).parent_path().string();
  std::ofstream(messy) << "rule T<A B C>{face A B C}\n";
  std::ofstream(tidy) << "rule T <A B C> { face A B C }\n";
  std::string output;
  EXPECT_EQ(test::run_command(std::string(ANYGEO_FMT) + " --check " + folder, output), 1);
  EXPECT_EQ(output, messy + "\n");
  EXPECT_EQ(test::run_command(std::string(ANYGEO_FMT) + " " + messy + " " + tidy, output), 0) << output;
  EXPECT_EQ(test::read_text(messy), "rule T <A B C> { face A B C }\n");
  EXPECT_EQ(test::run_command(std::string(ANYGEO_FMT) + " --check " + folder, output), 0) << output;
  EXPECT_EQ(test::run_command("printf 'param w=1' | " + std::string(ANYGEO_FMT) + " -", output), 0);
  EXPECT_EQ(output, "param w = 1\n");
  std::ofstream(messy) << "rule T <A B C> { face A B C\n";
  EXPECT_EQ(test::run_command(std::string(ANYGEO_FMT) + " " + messy, output), 2);
  EXPECT_NE(output.find(messy + ":"), std::string::npos) << output;
  EXPECT_EQ(test::read_text(messy), "rule T <A B C> { face A B C\n") << "a file that does not parse is left as it was";
}

}  // namespace
}  // namespace anygeo
