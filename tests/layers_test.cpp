// The layers' arrows, held file by file: every project header a file includes must come from a
// layer its own folder may use (grammar + compiler -> program <- runtime <- io <- api <- cli).
// The CMake libraries enforce the same at link time; this names the offending line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "tests/support.hpp"

namespace anygeo {
namespace {

// What each folder may include, besides its own headers. Front ends see only the public API.
const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"program", {}},
    {"grammar", {}},
    {"compiler", {"grammar", "program"}},
    {"runtime", {"program"}},
    {"io", {"runtime", "program"}},
    {"api", {"compiler", "io", "runtime", "program"}},
    {"cli", {"api/anygeo.hpp"}},
    {"bench", {"api/anygeo.hpp"}},
    {"fuzz", {"api/anygeo.hpp"}},
    {"examples", {"api/anygeo.hpp"}},
};

// "file:line: includes X" for every include that crosses a layer the wrong way.
std::vector<std::string> forbidden_includes(const std::filesystem::path& root) {
  const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::string> out;
  for (const auto& [folder, allowed] : kMayInclude) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp") continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string header = m[1];
        const std::string layer = header.substr(0, header.find('/'));
        if (layer == folder || allowed.count(layer) || allowed.count(header)) continue;
        out.push_back(std::filesystem::relative(entry.path(), root).string() + ":" + std::to_string(number) +
                      ": includes " + header);
      }
    }
  }
  return out;
}

TEST(Layers, NoFileIncludesAHeaderOfALayerAboveItOrBesideIt) {
  const auto forbidden = forbidden_includes(test::source_path(""));
  std::string list;
  for (const std::string& f : forbidden) list += f + "\n";
  EXPECT_TRUE(forbidden.empty()) << list;
}

TEST(Layers, TheCheckNamesAForbiddenInclude) {
  test::TempDir dir("layers");
  const std::filesystem::path root = dir.path("");
  for (const auto& [folder, allowed] : kMayInclude) std::filesystem::create_directories(root / folder);
  std::ofstream(root / "runtime" / "vm.cpp") << "#include \"runtime/vm.hpp\"\n#include \"compiler/ast.hpp\"\n";
  std::ofstream(root / "cli" / "main.cpp") << "#include \"api/anygeo.hpp\"\n  #include \"io/scene.hpp\"\n";
  const auto forbidden = forbidden_includes(root);
  ASSERT_EQ(forbidden.size(), 2u);
  EXPECT_EQ(forbidden[0], "cli/main.cpp:2: includes io/scene.hpp");
  EXPECT_EQ(forbidden[1], "runtime/vm.cpp:2: includes compiler/ast.hpp");
}

}  // namespace
}  // namespace anygeo
