// anygeo-run --sweep: a variant per combination of parameter values, each the run -D gives.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli/sweep.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// anygeo-run with these arguments: what it printed (stdout and stderr), and its exit status.
class SweepCli : public testing::Test {
 protected:
  std::string run(const std::string& arguments, int& status) const {
    std::string output;
    status = test::run_command(std::string(ANYGEO_RUN) + " " + arguments, output);
    return output;
  }
  std::string path(const std::string& name) const { return dir_.path(name); }
  std::string q10() const { return test::source_path("rules/lib/q10.rules"); }
  std::string subdivision43() const { return test::source_path("rules/q12_t9_p2_o10.rules"); }
  test::TempDir dir_{"sweep"};
};

TEST(Sweep, FiveValuesFromPointThreeToPointSevenAreTheFloat32sThatMinusDGives) {
  const std::vector<float> values = cli::sweep_values({"w1", 0.3, 0.7, 5});
  const std::vector<float> expected{std::strtof("0.3", nullptr), std::strtof("0.4", nullptr),
                                    std::strtof("0.5", nullptr), std::strtof("0.6", nullptr),
                                    std::strtof("0.7", nullptr)};
  EXPECT_EQ(values, expected);
  EXPECT_EQ(cli::sweep_values({"w1", 0.25, 9, 1}), std::vector<float>{0.25f});
}

TEST(Sweep, TwoSweepsGiveEveryCombinationTheFirstVaryingSlowest) {
  const auto variants = cli::sweep_variants({{"w1", 0.3, 0.7, 3}, {"w2", 0.1, 0.2, 2}});
  std::vector<std::string> labels;
  for (const auto& v : variants) labels.push_back(cli::variant_label(v));
  EXPECT_EQ(labels, (std::vector<std::string>{"w1 = 0.3, w2 = 0.1", "w1 = 0.3, w2 = 0.2", "w1 = 0.5, w2 = 0.1",
                                              "w1 = 0.5, w2 = 0.2", "w1 = 0.7, w2 = 0.1", "w1 = 0.7, w2 = 0.2"}));
  EXPECT_EQ(cli::variant_path("out/{w1}_{w2}-{w1}.obj", variants[2]), "out/0.5_0.1-0.5.obj");
}

TEST_F(SweepCli, EachVariantsFileEqualsTheSingleRunWithTheMatchingDefines) {
  int status;
  const std::string out =
      run(q10() + " -g 3 -j 2 --sweep u=0.3:0.7:3 --sweep v=0.4:0.6:2 -o '" + path("{u}_{v}.obj") + "'", status);
  ASSERT_EQ(status, 0) << out;
  int files = 0;
  for (const char* u : {"0.3", "0.5", "0.7"})
    for (const char* v : {"0.4", "0.6"}) {
      const std::string name = fmt::format("{}_{}.obj", u, v);
      ASSERT_TRUE(fs::exists(path(name))) << name << "\n" << out;
      run(fmt::format("{} -g 3 -j 1 -D u={} -D v={} -o {}", q10(), u, v, path("single.obj")), status);
      ASSERT_EQ(status, 0);
      EXPECT_TRUE(test::read_text(path(name)) == test::read_text(path("single.obj"))) << name;
      ++files;
    }
  EXPECT_EQ(files, 6);
  EXPECT_EQ(std::distance(fs::directory_iterator(path("")), fs::directory_iterator()), 7);  // and single.obj
}

TEST_F(SweepCli, AVariantsPictureEqualsTheSingleRunsPicture) {
  int status;
  run(subdivision43() + " -g 3 --size 300x200 --sweep w1=0.5:0.7:2 -o '" + path("w1_{w1}.png") + "'", status);
  ASSERT_EQ(status, 0);
  run(subdivision43() + " -g 3 --size 300x200 -D w1=0.7 -o " + path("single.png"), status);
  ASSERT_EQ(status, 0);
  EXPECT_TRUE(test::read_text(path("w1_0.7.png")) == test::read_text(path("single.png")));
}

TEST_F(SweepCli, TheSheetIsOnePngOfTheAskedSizeWithATileForEachVariant) {
  int status;
  const std::string out =
      run(subdivision43() + " -g 3 --size 640x480 --sweep w1=0.3:0.7:5 -o " + path("sheet.png"), status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("5 variants, generation 3"), std::string::npos) << out;
  const std::string png = test::read_text(path("sheet.png"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(png[at])) << 24) | (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(png[at + 2])) << 8) | std::uint32_t(std::uint8_t(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 640u);
  EXPECT_EQ(be32(20), 480u);
}

TEST_F(SweepCli, StatisticsOfEachVariantAreThoseOfTheSingleRun) {
  int status;
  const std::string out = run(q10() + " -g 4 --stats --format json --sweep u=0.3:0.7:3", status);
  ASSERT_EQ(status, 0) << out;
  const auto sweep = nlohmann::json::parse(out);
  EXPECT_EQ(sweep["document"], "sweep");
  ASSERT_EQ(sweep["variants"].size(), 3u);
  auto without_times = [](nlohmann::json generations) {
    for (auto& g : generations) g.erase("cpu_ms");
    return generations;
  };
  int i = 0;
  for (const char* u : {"0.3", "0.5", "0.7"}) {
    const nlohmann::json& variant = sweep["variants"][i++];
    EXPECT_EQ(variant["parameters"]["u"], std::strtod(u, nullptr));
    const auto single = nlohmann::json::parse(run(q10() + " -g 4 --stats --format json -D u=" + u, status));
    EXPECT_EQ(without_times(variant["generations"]), without_times(single["generations"])) << u;
    EXPECT_EQ(variant["summary"]["faces_by_size"], single["summary"]["faces_by_size"]);
  }
  const std::string table = run(q10() + " -g 2 --stats --sweep u=0.3:0.7:2", status);
  ASSERT_EQ(status, 0) << table;
  EXPECT_LT(table.find("u = 0.3:\n"), table.find("u = 0.7:\n")) << table;
}

TEST_F(SweepCli, VariantsRunSideBySideGiveWhatTheyGiveOneAtATime) {
  int status;
  auto without_times = [](nlohmann::json sweep) {
    for (auto& v : sweep["variants"]) {
      for (auto& g : v["generations"]) g.erase("cpu_ms");
      v.erase("summary");
    }
    return sweep;
  };
  const auto one =
      nlohmann::json::parse(run(subdivision43() + " -g 6 -j 1 --stats --format json --sweep w1=0.3:0.8:6", status));
  const auto three =
      nlohmann::json::parse(run(subdivision43() + " -g 6 -j 3 --stats --format json --sweep w1=0.3:0.8:6", status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(without_times(one), without_times(three));
  run(subdivision43() + " -g 5 -j 1 --sweep w1=0.3:0.8:6 -o '" + path("one_{w1}.ply") + "'", status);
  run(subdivision43() + " -g 5 -j 3 --sweep w1=0.3:0.8:6 -o '" + path("three_{w1}.ply") + "'", status);
  ASSERT_EQ(status, 0);
  for (const char* w1 : {"0.3", "0.4", "0.5", "0.6", "0.7", "0.8"}) {
    const std::string alone = test::read_text(path(std::string("one_") + w1 + ".ply"));
    EXPECT_GT(alone.size(), 5752u * 12) << w1;
    EXPECT_EQ(alone, test::read_text(path(std::string("three_") + w1 + ".ply"))) << w1;
  }
}

TEST_F(SweepCli, WithoutOutputEachVariantGetsASummaryLineInOrder) {
  int status;
  const std::string out = run(q10() + " -g 2 --sweep u=0.3:0.7:2 --sweep v=0.5:0.5:1", status);
  ASSERT_EQ(status, 0) << out;
  const std::size_t first = out.find("u = 0.3, v = 0.5: generation 2: "),
                    second = out.find("u = 0.7, v = 0.5: generation 2: ");
  EXPECT_NE(first, std::string::npos) << out;
  EXPECT_NE(second, std::string::npos) << out;
  EXPECT_LT(first, second);
}

TEST_F(SweepCli, EachVariantsSolidsWarnAsTheSingleRunsDo) {
  int status;
  const std::string out =
      run(subdivision43() + " -g 3 --solid 0.01 --frame-width 5 --sweep w1=0.5:0.66:2 -o " + path("s{w1}.stl"), status);
  ASSERT_EQ(status, 0) << out;
  const std::regex warning("warning: 172 of 172 shells were written whole, not framed");
  EXPECT_EQ(std::distance(std::sregex_iterator(out.begin(), out.end(), warning), std::sregex_iterator()), 2) << out;
}

TEST_F(SweepCli, BadSweepsAreRefusedWithExitTwoAndWriteNothing) {
  int status;
  const std::string pattern = " -g 2 -o '" + path("{u}.obj") + "'";
  for (const std::string& bad :
       {std::string("--sweep u=0.3:0.7:0"), std::string("--sweep u=0.3:0.7"), std::string("--sweep u=a:b:2"),
        std::string("--sweep u=0.3:0.7:2 -D u=0.5"), std::string("--sweep u=0.3:0.7:2 --sweep u=0.1:0.2:2"),
        std::string("--sweep u=0:1:1000 --sweep v=0:1:2"), std::string("--sweep u=0.3:0.7:2 --count")}) {
    const std::string out = run(q10() + pattern + " " + bad, status);
    EXPECT_EQ(status, 2) << bad << "\n" << out;
    EXPECT_NE(out.find("anygeo-run: "), std::string::npos) << out;
  }
  std::string out = run(q10() + " -g 1 -o " + path("sheet.png") + " --sweep u=0.1:0.9:13", status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("a sheet draws 12 variants at most; this sweep has 13"), std::string::npos) << out;
  out = run(q10() + " -g 1 -o '" + path("{u}.obj") + "' --sweep u=0.1:0.9:2 --sweep v=0.1:0.9:2", status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("does not name {v}: the variants' files would overwrite each other"), std::string::npos) << out;
  out = run(test::source_path("examples/crown-hall/framework.facade") + " --sweep u=0.1:0.9:2", status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("--sweep runs a rule file's parameters, not a facade's"), std::string::npos) << out;
  EXPECT_TRUE(dir_.empty());
}

TEST_F(SweepCli, AnUnknownParameterIsTheErrorMinusDGives) {
  int status;
  const std::string out = run(subdivision43() + " -g 1 --sweep nope=0:1:2", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("-D nope: the file has no parameter 'nope' (its parameters: w1, w2, half)"), std::string::npos)
      << out;
}

TEST_F(SweepCli, MaxFacesAppliesToEachVariantsFile) {
  int status;
  const std::string out =
      run(subdivision43() + " -g 3 --max-faces 10 --sweep w1=0.5:0.7:2 -o '" + path("{w1}.obj") + "'", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("more than --max-faces 10"), std::string::npos) << out;
  EXPECT_TRUE(dir_.empty());
}

}  // namespace
}  // namespace anygeo
