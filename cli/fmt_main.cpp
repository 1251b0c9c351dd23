// anygeo-fmt: rule files in the one layout (docs/language.md#layout), as gofmt and clang-format
// do for theirs. Everything it does is the library's format_rule_text; this file turns arguments
// into files and the result into files written, or, with --check, the list of those that would be.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>

#include "api/anygeo.hpp"

namespace anygeo::cli {
namespace {

namespace fs = std::filesystem;

// The rule files named: files as they are, folders' .rules files, searched through, in order.
std::vector<std::string> rule_files(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    if (!fs::is_directory(p)) {
      out.push_back(p);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.is_regular_file() && e.path().extension() == ".rules") found.push_back(e.path().generic_string());
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

// 0 laid out as it was, 1 changed (written, or listed with --check), 2 not laid out.
int format_one(const std::string& path, bool check, bool to_stdout) {
  if (path.ends_with(".facade")) {
    fmt::print(stderr, "anygeo-fmt: {}: facades are not laid out yet, only rule files (.rules)\n", path);
    return 2;
  }
  std::string text;
  if (path == "-")
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  else
    text = read_rule_text(path);
  const Formatting formatted = format_rule_text(path == "-" ? "<stdin>" : path, text);
  if (!formatted.text) {
    std::fputs(formatted.diagnostics_text.c_str(), stderr);
    return 2;
  }
  if (to_stdout || path == "-") {
    std::fputs(formatted.text->c_str(), stdout);
    return 0;
  }
  if (*formatted.text == text) return 0;
  if (check)
    fmt::print("{}\n", path);
  else
    write_file(path, *formatted.text);
  return 1;
}

}  // namespace
}  // namespace anygeo::cli

int main(int argc, char** argv) {
  anygeo::remove_temporaries_on_signals();
  std::vector<std::string> paths;
  bool check = false, to_stdout = false;
  CLI::App app{"anygeo-fmt: rule files in the one layout, comments where they were, the meaning unchanged"};
  app.add_option("PATH", paths, "rule files, folders (their .rules files, searched through), or - for stdin to stdout")
      ->required();
  app.add_flag("--check", check, "write nothing: list the files not in the layout, and exit with 1 if there are any");
  app.add_flag("--stdout", to_stdout, "print each file laid out instead of writing it");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (check && to_stdout) {
    fmt::print(stderr, "anygeo-fmt: --check writes nothing and --stdout prints the files: choose one\n");
    return 2;
  }
  bool changed = false, failed = false;
  try {
    for (const std::string& path : anygeo::cli::rule_files(paths)) {
      try {
        const int result = anygeo::cli::format_one(path, check, to_stdout);
        changed |= result == 1;
        failed |= result == 2;
      } catch (const std::exception& e) {
        fmt::print(stderr, "anygeo-fmt: {}\n", e.what());
        failed = true;
      }
    }
  } catch (const std::exception& e) {  // a folder that cannot be searched
    fmt::print(stderr, "anygeo-fmt: {}\n", e.what());
    return 2;
  }
  if (failed) return 2;
  return check && changed ? 1 : 0;
}
