// The layers' arrows, held file by file: every project header a file includes must come from a
// layer its own folder may use (grammar + compiler -> program <- runtime <- io <- api <- cli,
// python, js, studio <- playground, bench, fuzz, examples), and the public header from none.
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

// The public header, at the bottom of every layer: its value types are the vocabulary that every
// layer speaks (as Lua's internals include lua.h), and it includes nothing of the project.
constexpr const char* kPublicHeader = "api/anygeo.hpp";

// What each folder may include, besides its own headers and the public header. A file is held to
// the rule of the deepest folder that has one. Front ends see only the public headers; the
// benchmarks' runtime plugins (a hand-written expander, guards, a counting sink) implement the
// runtime's own interfaces, so they alone see inside.
const std::map<std::string, std::set<std::string>> kMayInclude = {
    {"program", {}},
    {"grammar", {}},
    {"compiler", {"grammar", "program"}},
    {"runtime", {"program"}},
    {"io", {"runtime", "program"}},
    {"api", {"compiler", "io", "runtime", "program"}},
    {"cli", {"api/documents.hpp"}},
    {"bench", {"studio", "lsp"}},  // bench_studio and bench_lsp time the studio's and the server's own work
    {"bench/plugins", {"runtime", "program"}},
    {"fuzz", {}},
    {"examples", {}},
    {"python", {"api/documents.hpp"}},
    {"js", {"api/documents.hpp"}},
    {"playground", {"api/documents.hpp", "studio"}},  // the studio's answers, without its server
    {"studio", {"api/documents.hpp"}},
    {"lsp", {}},
};

// The headers of the C++ standard library that the public headers may include: nothing else.
const std::set<std::string> kStandardHeaders = {
    "algorithm", "array",  "atomic", "cstddef",  "cstdint",   "functional", "initializer_list",
    "limits",    "memory", "new",    "optional", "stdexcept", "string",     "string_view",
    "utility",   "vector", "map",    "set",      "span",      "variant",    "cmath",
};

// The project header a line includes ("runtime/vm.hpp"), or nothing; `angled` for <...> ones.
std::optional<std::string> included(const std::string& line, bool angled = false) {
  std::size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return std::nullopt;
  at = line.find_first_not_of(" \t", at + 1);
  if (at == std::string::npos || line.compare(at, 7, "include") != 0) return std::nullopt;
  const std::size_t open = line.find_first_not_of(" \t", at + 7);
  if (open == std::string::npos || line[open] != (angled ? '<' : '"')) return std::nullopt;
  const std::size_t close = line.find(angled ? '>' : '"', open + 1);
  if (close == std::string::npos) return std::nullopt;
  return line.substr(open + 1, close - open - 1);
}

// The rule a file is held to: the deepest folder of kMayInclude it is in.
std::string folder_of(const std::filesystem::path& relative) {
  std::string best;
  const std::string path = relative.generic_string();
  for (const auto& entry : kMayInclude) {
    const std::string& folder = entry.first;
    if (path.starts_with(folder + "/") && folder.size() > best.size()) best = folder;
  }
  return best;
}

// "file:line: includes X" for every include that crosses a layer the wrong way.
std::vector<std::string> forbidden_includes(const std::filesystem::path& root) {
  std::vector<std::string> out;
  std::set<std::filesystem::path> seen;
  for (const auto& top : kMayInclude) {
    if (!std::filesystem::exists(root / top.first)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / top.first)) {
      const std::string ext = entry.path().extension().string();
      if ((ext != ".hpp" && ext != ".cpp") || !seen.insert(entry.path()).second) continue;
      const std::filesystem::path relative = std::filesystem::relative(entry.path(), root);
      const std::string folder = folder_of(relative);
      const std::set<std::string>& allowed = kMayInclude.at(folder);
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        const std::optional<std::string> header_of_line = included(line);
        if (!header_of_line) continue;
        const std::string& header = *header_of_line;
        const std::string layer = header.substr(0, header.find('/'));
        if (header == kPublicHeader || header.starts_with(folder + "/") || allowed.count(layer) ||
            allowed.count(header))
          continue;
        out.push_back(relative.generic_string() + ":" + std::to_string(number) + ": includes " + header);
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

// The compiler checks that it stands alone (tests/standalone/); this, that what it stands on is
// the standard library only, which a compiler with /usr/include on its path cannot tell.
TEST(Layers, ThePublicHeaderIncludesTheStandardLibraryAlone) {
  std::ifstream in(test::source_path(kPublicHeader));
  std::string line, list;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto project = included(line)) list += std::to_string(number) + ": \"" + *project + "\"\n";
    if (const auto library = included(line, true); library && !kStandardHeaders.count(*library))
      list += std::to_string(number) + ": <" + *library + ">\n";
  }
  EXPECT_EQ(list, "");
}

TEST(Layers, TheDocumentsHeaderStandsOnThePublicHeaderAndNlohmannsAlone) {
  std::ifstream in(test::source_path("api/documents.hpp"));
  std::string line, list;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto project = included(line); project && *project != kPublicHeader)
      list += std::to_string(number) + ": \"" + *project + "\"\n";
    if (const auto library = included(line, true);
        library && !kStandardHeaders.count(*library) && *library != "nlohmann/json.hpp")
      list += std::to_string(number) + ": <" + *library + ">\n";
  }
  EXPECT_EQ(list, "");
}

TEST(Layers, TheCheckNamesAForbiddenInclude) {
  test::TempDir dir("layers");
  const std::filesystem::path root = dir.path("");
  for (const auto& [folder, allowed] : kMayInclude) std::filesystem::create_directories(root / folder);
  std::ofstream(root / "runtime" / "vm.cpp") << "#include \"runtime/vm.hpp\"\n#include \"compiler/ast.hpp\"\n";
  std::ofstream(root / "cli" / "main.cpp") << "#include \"api/anygeo.hpp\"\n  #include \"io/scene.hpp\"\n";
  std::filesystem::create_directories(root / "bench" / "plugins");
  std::ofstream(root / "bench" / "plugins" / "kernel.hpp") << "#include \"runtime/expander.hpp\"\n";
  std::ofstream(root / "bench" / "bench_x.cpp")
      << "#include \"bench/plugins/kernel.hpp\"\n#include \"runtime/vm.hpp\"\n";
  const auto forbidden = forbidden_includes(root);
  ASSERT_EQ(forbidden.size(), 3u);
  EXPECT_EQ(forbidden[0], "bench/bench_x.cpp:2: includes runtime/vm.hpp");
  EXPECT_EQ(forbidden[1], "cli/main.cpp:2: includes io/scene.hpp");
  EXPECT_EQ(forbidden[2], "runtime/vm.cpp:2: includes compiler/ast.hpp");
}

}  // namespace
}  // namespace anygeo
