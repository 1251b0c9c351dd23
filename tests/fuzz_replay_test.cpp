// Every saved fuzz input, and every input that once crashed a target, replayed through the
// targets on each test run: a finding stays fixed.
#include <gtest/gtest.h>

#include <filesystem>

#include "fuzz/targets.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

struct Input {
  std::string target, path;
};

std::vector<Input> inputs() {
  std::vector<Input> out;
  for (const char* target : {"parse_compile", "compile_run"}) {
    for (const auto& e : fs::directory_iterator(test::source_path(std::string("fuzz/corpus/") + target)))
      out.push_back({target, e.path().string()});
  }
  for (const auto& e : fs::directory_iterator(test::source_path("fuzz/regressions"))) {
    const std::string name = e.path().filename().string();
    if (name == "README.md") continue;
    out.push_back({name.substr(0, name.find('-')), e.path().string()});
  }
  return out;
}

void replay(const Input& input) {
  const std::string bytes = test::read_text(input.path);
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  if (input.target == "parse_compile")
    fuzz::parse_compile(data, bytes.size());
  else if (input.target == "compile_run")
    fuzz::compile_run(data, bytes.size());
  else
    ADD_FAILURE() << input.path << ": a regression's name starts with its target, e.g. compile_run-crash.bin";
}

TEST(FuzzReplay, EverySavedInputRunsThroughItsTargetWithoutACrash) {
  const auto all = inputs();
  ASSERT_GT(all.size(), 20u);
  for (const Input& input : all) {
    SCOPED_TRACE(input.path);
    replay(input);
  }
}

}  // namespace
}  // namespace anygeo
