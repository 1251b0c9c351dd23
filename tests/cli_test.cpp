// anygeo-run as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& arguments, int& status) {
  std::string output;
  status = test::run_command(std::string(ANYGEO_RUN) + " " + arguments, output);
  return output;
}

class Cli : public testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }
  std::string rules() const { return test::source_path("rules/q12_t9_p2_o10.rules"); }
  test::TempDir dir_{"cli"};
};

TEST_F(Cli, GenerationSevenAsObjHasTheSeedsFacesBySize) {
  int status;
  const std::string out = run(rules() + " -g 7 -o " + path("g7.obj"), status);
  ASSERT_EQ(status, 0) << out;
  std::istringstream obj(test::read_text(path("g7.obj")));
  std::map<int, int> by_size;
  std::string line;
  while (std::getline(obj, line))
    if (line.starts_with("f ")) ++by_size[static_cast<int>(std::count(line.begin(), line.end(), ' '))];
  EXPECT_EQ(by_size, (std::map<int, int>{{3, 111384}, {4, 60408}, {5, 6624}, {8, 12280}}));
}

TEST_F(Cli, StatsReportTheSeedsNodeCount) {
  int status;
  const std::string out = run(rules() + " -g 7 --stats", status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find(" 450161 "), std::string::npos) << out;
  EXPECT_NE(out.find("generation 7: 190696 faces (111384 triangles, 60408 quads, 6624 pentagons, 12280 octagons)"),
            std::string::npos)
      << out;
}

TEST_F(Cli, ABadRuleFileGivesLocatedErrorsAndExitCodeOne) {
  int status;
  const std::string out = run(test::source_path("tests/diagnostics/syntax_errors.rules"), status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("syntax_errors.rules:2:23: error: expected ','"), std::string::npos) << out;
  EXPECT_NE(out.find("errors in"), std::string::npos) << out;
}

TEST_F(Cli, DeepNestingIsALocatedErrorNotACrash) {
  for (const std::string& nest : {std::string(200000, '-') + "1", std::string(100000, '(') + "1"}) {
    std::ofstream(path("deep.rules")) << "param w = " << nest << "\nrule T <A B C> { face A B C }\n";
    int status;
    const std::string out = run(path("deep.rules"), status);
    EXPECT_EQ(status, 1) << out.substr(0, 300);
    EXPECT_NE(out.find("expression nested too deeply (the limit is 200 levels)"), std::string::npos);
  }
}

TEST_F(Cli, AnUnknownOutputFormatIsRefusedAndWritesNothing) {
  int status;
  const std::string out = run(rules() + " -g 2 -o " + path("g2.xyz"), status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("unknown output format"), std::string::npos) << out;
  EXPECT_TRUE(dir_.empty());
}

TEST_F(Cli, AnOutputLargerThanMaxFacesIsRefusedBeforeAnyWork) {
  int status;
  const std::string out = run(rules() + " -g 6 --max-faces 1000 -o " + path("g6.obj"), status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("generation 6 has 33,560 faces, more than --max-faces 1000"), std::string::npos) << out;
  EXPECT_TRUE(dir_.empty());
}

TEST_F(Cli, AnUnknownDefineAndAMissingFileAreErrors) {
  int status;
  std::string out = run(rules() + " -D nope=1", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("-D nope: the file has no parameter 'nope' (its parameters: w1, w2, half)"), std::string::npos)
      << out;
  out = run(path("absent.rules"), status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("absent.rules: cannot open: No such file or directory"), std::string::npos) << out;
  out = run(rules() + " -D w1=abc", status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("must be a finite float32 number"), std::string::npos) << out;
}

TEST_F(Cli, CountAnswersForGenerationThirtyWithoutRunning) {
  int status;
  const std::string out = run(rules() + " --count -g 30", status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("generation 12: 1,193,728,904 faces"), std::string::npos) << out;
  EXPECT_NE(out.find("generation 30: "), std::string::npos) << out;
  const std::string deep = run(rules() + " --count -g 80", status);
  EXPECT_NE(deep.find("more than 2^128 faces"), std::string::npos) << deep;
}

// Where chance decides, the mean over seeds comes before the bound; where the face does, the bound
// alone.
TEST_F(Cli, CountGivesTheMeanWhereChanceDecidesAndTheBoundWhereTheFaceDoes) {
  int status;
  const std::string chance = run(test::source_path("examples/choices/weathered.rules") + " --count -g 4", status);
  ASSERT_EQ(status, 0) << chance;
  EXPECT_NE(chance.find("generation 4: depends on chance; about 221 faces (221 quads), 886 corners; at most 256 faces "
                        "(by size at most 256 quads), 1,024 corners\n"),
            std::string::npos)
      << chance;
  const std::string face = run(test::source_path("examples/choices/adaptive.rules") + " --count -g 4", status);
  ASSERT_EQ(status, 0) << face;
  EXPECT_NE(face.find("generation 4: depends on the geometry; at most "), std::string::npos) << face;
  EXPECT_EQ(face.find("about"), std::string::npos) << face;
  // A run that writes a file says what it will make first: the mean, and the bound.
  const std::string written =
      run(test::source_path("examples/choices/weathered.rules") + " -g 9 -o " + path("w.ply"), status);
  ASSERT_EQ(status, 0) << written;
  EXPECT_EQ(written.find(
                "generation 9: about 86,000 faces (at most 262,144), about 4 MB of positions, about 3 MB of PLY\n"),
            0u)
      << written;
  // A file refused by the bound says what the mean would write.
  const std::string refused =
      run(test::source_path("examples/choices/weathered.rules") + " -g 9 --max-faces 100000 -o " + path("refused.ply"),
          status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(refused.find("generation 9 may have up to 262,144 faces (about 86,000 by the mean over seeds), more than "
                         "--max-faces 100000 (about 10 MB at most, 3 MB by the mean); raise it to write it"),
            std::string::npos)
      << refused;
  EXPECT_FALSE(std::filesystem::exists(path("refused.ply")));
}

TEST_F(Cli, ABigRunStatesItsSizeFirstAndDrawsNoProgressBarWhenStderrIsNoTerminal) {
  int status;
  const std::string out = run(rules() + " -g 11 -j 2", status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("generation 11: 207,745,048 faces, 9.2 GB of positions"), 0u) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  EXPECT_EQ(out.find("faces/s"), std::string::npos) << out;
  // Memory stays bounded by the stages, whatever the generation.
  const std::size_t at = out.find("peak memory ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_LT(std::stoi(out.substr(at + 12)), 256) << out;
}

TEST_F(Cli, OutputIsTheSameForAnyThreadCount) {
  int status;
  run(rules() + " -g 6 -j 1 -o " + path("a.obj"), status);
  ASSERT_EQ(status, 0);
  run(rules() + " -g 6 -j 2 --units-per-task 1 -o " + path("b.obj"), status);
  ASSERT_EQ(status, 0);
  EXPECT_TRUE(test::read_text(path("a.obj")) == test::read_text(path("b.obj")));
}

TEST_F(Cli, AnUnknownFlagADirectoryAndAFailedWriteAreErrorsThatLeaveNothingBehind) {
  int status;
  std::string out = run(rules() + " --frobnicate", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("The following argument was not expected: --frobnicate"), std::string::npos) << out;
  out = run(dir_.path(""), status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("cannot read: it is a directory"), std::string::npos) << out;
  // A file-size limit fails the write as a full disk would (SIGXFSZ ignored, so write() says EFBIG).
  std::string limited;
  status = test::run_command("bash -c \"ulimit -f 64; trap '' XFSZ; " + std::string(ANYGEO_RUN) + " " + rules() +
                                 " -g 7 -o " + path("g7.obj") + "\"",
                             limited);
  EXPECT_EQ(status, 1) << limited;
  EXPECT_NE(limited.find("g7.obj: cannot write: File too large"), std::string::npos) << limited;
  EXPECT_TRUE(dir_.empty());
}

// On a terminal (script(1) gives the run one) the bar is redrawn as the faces come and ends at the
// run's own count, then a new line; into a file or a pipe it is never drawn.
TEST_F(Cli, OnATerminalAProgressBarFollowsTheRunAndEndsAtItsCount) {
  std::string shown;
  int status = test::run_command("script -qec '" + std::string(ANYGEO_RUN) + " " + rules() + " -g 9 --no-sync -o " +
                                     path("g9.ply") + "' /dev/null",
                                 shown);
  ASSERT_EQ(status, 0) << shown;
  std::size_t redraws = 0;
  for (std::size_t at = shown.find("\r["); at != std::string::npos; at = shown.find("\r[", at + 1)) ++redraws;
  EXPECT_GE(redraws, 2u) << shown;
  const std::size_t last = shown.rfind("\r[");
  ASSERT_NE(last, std::string::npos) << shown;
  const std::string bar = shown.substr(last, shown.find('\n', last) - last);
  EXPECT_NE(bar.find("[" + std::string(30, '#') + "] 100.0%  6,298,648 / 6,298,648 faces"), std::string::npos) << bar;
  EXPECT_EQ(bar.find("about"), std::string::npos) << bar;  // the count is exact: no estimate
  const std::string piped = run(rules() + " -g 9 --no-sync -o " + path("g9.ply"), status);
  ASSERT_EQ(status, 0) << piped;
  EXPECT_EQ(piped.find("\r["), std::string::npos) << piped;

  // Where chance decides the count, the bar estimates it ("about"), and ends at the count made.
  status = test::run_command("script -qec '" + std::string(ANYGEO_RUN) + " " +
                                 test::source_path("examples/choices/weathered.rules") +
                                 " -g 12 -j 1 --max-faces 20000000 --no-sync -o " + path("w.ply") + "' /dev/null",
                             shown);
  ASSERT_EQ(status, 0) << shown;
  EXPECT_NE(shown.find("faces (at most 16,777,216)"), std::string::npos) << shown;
  EXPECT_NE(shown.find(" / about "), std::string::npos) << shown;
  const std::string made = shown.substr(shown.find("generation 12: ", shown.find("\r[")) + 15);
  const std::string faces = made.substr(0, made.find(' '));
  const std::string end = shown.substr(shown.rfind("\r["));
  std::string counted = faces;
  for (int at = static_cast<int>(counted.size()) - 3; at > 0; at -= 3)
    counted.insert(static_cast<std::size_t>(at), 1, ',');
  EXPECT_NE(end.find("100.0%  " + counted + " / " + counted + " faces"), std::string::npos) << end << "\n" << faces;
}

// Each option given wrong is one error saying what is expected, a non-zero exit and no file.
TEST_F(Cli, EachMistakenOptionIsOneErrorSayingWhatIsExpected) {
  const std::string png = " -o " + path("out.png");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" -g 40", "a run goes to generation 24 at most; --count gives the counts of any generation"},
      {" --sheet 0:30" + png, "--sheet 0:30: expected A-B, generations 0 to 24, at most 12 of them, e.g. 1-6"},
      {" --sweep w1=0:inf:3 -g 2" + png, "--sweep w1=0:inf:3: FROM and TO must be finite float32 numbers"},
      {" --sweep w1=0.1:0.9:3 -g 2 -o " + path("out.obj"),
       "with --sweep, -o is one contact sheet (.png) or a file per variant, its name a pattern such as 'out/{w1}.obj'"},
      {" --sweep w1=0.1:0.9:3 -g 2 -o " + path("out_{w2}.obj"),
       "-o " + path("out_{w2}.obj") + " does not name {w1}: the variants' files would overwrite each other"},
      {" --size axb -g 2" + png, "--size axb: expected WIDTHxHEIGHT in pixels, e.g. 1600x1200"},
      {" --size 10x10 -g 2" + png, "--size 10x10: a picture is 16 to 20000 pixels a side"},
      {" --frame sideways -g 2" + png, "--frame sideways: expected face, world, or a direction X,Y,Z such as 0,-1,0"},
  };
  for (const auto& [options, message] : cases) {
    int status;
    const std::string out = run(rules() + options, status);
    EXPECT_NE(status, 0) << options;
    EXPECT_NE(out.find("anygeo-run: " + message), std::string::npos) << options << "\n" << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), ':') > 0 && out.find("anygeo-run: ") == out.rfind("anygeo-run: "),
              true)
        << "more than one error: " << out;
  }
  int status;
  const std::string facade =
      run(test::source_path("examples/crown-hall/building.facade") + " -g 2 -o " + path("out.obj"), status);
  EXPECT_NE(status, 0);
  EXPECT_NE(facade.find("a facade sets each panel's generation and start itself"), std::string::npos) << facade;
  EXPECT_TRUE(dir_.empty());
  const std::string help = run("--help", status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(help.find("Usage: "), std::string::npos) << help;
  EXPECT_NE(help.find("--no-sync"), std::string::npos) << help;
}

// /dev/zero named as the rule file never ends: it is refused once past the limit, not read for ever.
TEST_F(Cli, ARuleFileThatNeverEndsIsRefusedPastTheSizeLimit) {
  int status;
  const std::string out = run("/dev/zero", status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(out.find("/dev/zero: larger than 64 MiB: not a rule file"), std::string::npos) << out;
}

TEST_F(Cli, DumpPrintsEachRulesBytecode) {
  int status;
  const std::string out = run(rules() + " --dump", status);
  ASSERT_EQ(status, 0) << out;
  for (const char* rule :
       {"rule Q12 (4 corners)", "rule T9 (3 corners)", "rule P2 (5 corners)", "rule O10 (8 corners)"})
    EXPECT_NE(out.find(rule), std::string::npos) << out;
}

}  // namespace
}  // namespace anygeo

namespace anygeo {
namespace {

TEST(CliSignals, AnInterruptedExportLeavesNoFileBehind) {
  test::TempDir dir("signals");
  for (const char* signal : {"INT", "TERM"}) {
    std::string out;
    // Generation 9 takes about a second to write; the signal comes once its temporary file is there
    // (a background job of a script starts with SIGINT ignored until anygeo-run sets its handler,
    // which a sanitizer build on a busy machine may not have done 0.3 s in), a tenth of a second on.
    const std::string command =
        std::string(ANYGEO_RUN) + " " + test::source_path("rules/q12_t9_p2_o10.rules") + " -g 9 -j 1 -o " +
        dir.path("g9.ply") + " & pid=$!; for i in $(seq 500); do " + "[ -n \"$(ls -A " + dir.path("") +
        ")\" ] && break; sleep 0.02; done; sleep 0.1; kill -" + signal + " $pid; wait $pid; echo status=$?";
    test::run_command("bash -c '" + command + "'", out);
    EXPECT_NE(out.find(std::string("status=") + (std::string(signal) == "INT" ? "130" : "143")), std::string::npos)
        << out;
    EXPECT_TRUE(dir.empty()) << signal;
  }
}

}  // namespace
}  // namespace anygeo
