// anygeo-run --html: the design it puts into the configurator's page, and what it refuses. The page
// itself, opened in a browser offline, is tests/configurator/configurator.test.mjs's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSlot = R"(<script type="application/json" id="anygeo-design">null</script>)";

class ConfiguratorCommand : public testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(page_) << "<!doctype html><title>a page</title>\n" << kSlot << "\n<p>the rest</p>\n";
  }
  // anygeo-run ARGUMENTS, with this test's page as the configurator's.
  std::string run(const std::string& arguments, int& status, const std::string& page = {}) {
    std::string output;
    status =
        test::run_command("ANYGEO_CONFIGURATOR='" + (page.empty() ? page_ : page) + "' " + ANYGEO_RUN + " " + arguments,
                          output);
    return output;
  }
  static std::string read(const std::string& path) {
    std::ostringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    return text.str();
  }
  // The design in a written page's slot.
  static nlohmann::json design_in(const std::string& page) {
    const std::string open = R"(<script type="application/json" id="anygeo-design">)";
    const std::size_t begin = page.find(open) + open.size();
    return nlohmann::json::parse(page.substr(begin, page.find("</script>", begin) - begin));
  }
  test::TempDir dir_{"configurator"};
  std::string page_ = dir_.path("page.html");
};

TEST_F(ConfiguratorCommand, TheDesignGoesIntoThePageWithTheFilesItImportsNamedFromTheFolderThatHoldsThemAll) {
  int status;
  const std::string out = dir_.path("sub43.html");
  const std::string said =
      run(test::source_path("rules/q12_t9_p2_o10.rules") + " -g 3 -D w1=0.25 --seed 7 --view 10,20 --html " + out,
          status);
  ASSERT_EQ(status, 0) << said;
  EXPECT_NE(said.find("wrote " + out + ": "), std::string::npos) << said;
  const std::string page = read(out);
  EXPECT_TRUE(page.starts_with("<!doctype html><title>a page</title>\n<script")) << page.substr(0, 80);
  EXPECT_TRUE(page.ends_with("</script>\n<p>the rest</p>\n"));
  const nlohmann::json design = design_in(page);
  EXPECT_EQ(design["path"], "q12_t9_p2_o10.rules");
  EXPECT_EQ(design["text"], read(test::source_path("rules/q12_t9_p2_o10.rules")));
  EXPECT_EQ(design["generation"], 3);
  EXPECT_EQ(design["seed"], "7");
  EXPECT_EQ(design["defines"], nlohmann::json({{"w1", 0.25}}));
  EXPECT_EQ(design["view"], nlohmann::json({{"azimuth", 10.0}, {"elevation", 20.0}}));
  ASSERT_EQ(design["files"].size(), 4u) << design["files"];
  for (const char* rule : {"lib/q12.rules", "lib/t9.rules", "lib/p2.rules", "lib/o10.rules"})
    EXPECT_EQ(design["files"][rule], read(test::source_path(std::string("rules/") + rule))) << rule;
}

TEST_F(ConfiguratorCommand, AFacadeCarriesItsSubdivisionsAndItsMeshAndNoTextEndsThePagesScriptElement) {
  // A facade beside a mesh whose comment says "</script>": the page's JSON writes its "<" escaped.
  const fs::path folder = dir_.path("hall");
  fs::create_directories(folder / "lib");
  for (const char* rules : {"q3_t5.rules", "lib/q3.rules", "lib/t5.rules"})
    fs::copy_file(test::source_path(std::string("rules/") + rules), folder / rules);
  std::ofstream(folder / "wall.obj")
      << "# </script><script>alert(1)</script>\nv 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nf 1 2 3 4\n";
  std::ofstream(folder / "hall.facade") << "mesh \"wall.obj\"\npanel all use \"q3_t5.rules\" generation 2\n";
  int status;
  const std::string out = dir_.path("hall.html");
  const std::string said = run((folder / "hall.facade").string() + " --html " + out, status);
  ASSERT_EQ(status, 0) << said;
  const std::string page = read(out);
  EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
  const nlohmann::json design = design_in(page);
  EXPECT_EQ(design["path"], "hall.facade");
  EXPECT_EQ(design["files"]["wall.obj"], read((folder / "wall.obj").string()));
  ASSERT_EQ(design["files"].size(), 4u) << design["files"];
  for (const char* carried : {"q3_t5.rules", "lib/q3.rules", "lib/t5.rules"})
    EXPECT_EQ(design["files"][carried], read((folder / carried).string())) << carried;
}

TEST_F(ConfiguratorCommand, AFileWithErrorsAMissingPageAndOptionsThatRunNothingHereWriteNothing) {
  const std::string out = dir_.path("out.html");
  const std::string broken = dir_.path("broken.rules");
  std::ofstream(broken) << "rule Q <A B C D> {\n  emit <A B nowhere D>\n}\n";
  int status;
  std::string said = run(broken + " --html " + out, status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(said.find("broken.rules:2:"), std::string::npos) << said;

  said = run(test::source_path("rules/q12_t9_p2_o10.rules") + " --html " + out, status, dir_.path("absent.html"));
  EXPECT_EQ(status, 1);
  EXPECT_NE(said.find("--html needs the configurator page that scripts/site builds, and " + dir_.path("absent.html") +
                      " is not there"),
            std::string::npos)
      << said;

  for (const auto& [options, message] : std::vector<std::pair<std::string, std::string>>{
           {" --html " + out + " -o " + dir_.path("g.obj"), "--html writes the design's configurator: not with -o"},
           {" --html " + out + " --start " + test::source_path("examples/crown-hall/building.obj"),
            "--html writes the design's configurator: not with -o"},
           {" --html " + dir_.path("out.txt"), "a page's name ends in .html"},
           {" --html " + out + " --view 0,120", "a configurator looks from an elevation of -90 to 90 degrees"}}) {
    said = run(test::source_path("rules/q12_t9_p2_o10.rules") + options, status);
    EXPECT_NE(status, 0) << options;
    EXPECT_NE(said.find(message), std::string::npos) << options << "\n" << said;
  }
  for (const std::string& name : {std::string("out.html"), std::string("g.obj"), std::string("out.txt")})
    EXPECT_FALSE(fs::exists(dir_.path(name))) << name;
}

}  // namespace
}  // namespace anygeo
