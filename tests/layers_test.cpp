// The layers' arrows, held file by file: every project header a file includes must come from a
// layer its own folder may use (grammar + compiler -> program <- runtime <- io <- api <- cli, python).
// The CMake libraries enforce the same at link time; this names the offending line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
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
    {"cli", {"api/anygeo.hpp", "api/documents.hpp"}},
    {"bench", {"api/anygeo.hpp", "studio"}},  // bench_studio times the studio's own run
    {"fuzz", {"api/anygeo.hpp"}},
    {"examples", {"api/anygeo.hpp"}},
    {"python", {"api/anygeo.hpp", "api/documents.hpp"}},
    {"studio", {"api/anygeo.hpp", "api/documents.hpp"}},
};

// The project header a line includes ("runtime/vm.hpp"), or nothing.
std::optional<std::string> included(const std::string& line) {
  std::size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return std::nullopt;
  at = line.find_first_not_of(" \t", at + 1);
  if (at == std::string::npos || line.compare(at, 7, "include") != 0) return std::nullopt;
  const std::size_t open = line.find_first_not_of(" \t", at + 7);
  if (open == std::string::npos || line[open] != '"') return std::nullopt;
  const std::size_t close = line.find('"', open + 1);
  if (close == std::string::npos) return std::nullopt;
  return line.substr(open + 1, close - open - 1);
}

// "file:line: includes X" for every include that crosses a layer the wrong way.
std::vector<std::string> forbidden_includes(const std::filesystem::path& root) {
  std::vector<std::string> out;
  for (const auto& [folder, allowed] : kMayInclude) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp") continue;
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        const std::optional<std::string> header_of_line = included(line);
        if (!header_of_line) continue;
        const std::string& header = *header_of_line;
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
