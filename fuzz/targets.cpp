#include "fuzz/targets.hpp"

#include <stdexcept>
#include <string>

#include "compiler/compiler.hpp"
#include "compiler/disassembler.hpp"
#include "compiler/facade.hpp"
#include "fuzz/rule_generator.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo::fuzz {

// Runs stay small, so that an input is judged in milliseconds.
constexpr std::uint64_t kMaxFaces = 20000;
constexpr int kMaxGenerations = 4;

// Imports read no files while fuzzing: "lib.rules" is a small library held here, and
// "fuzz.rules" is the input itself (so that the fuzzer can find import cycles).
constexpr const char* kLibrary = R"(param w = 0.5
rule T <A B C> { node m = edge(B, C, w) + w  face m A B  face m C A }
expect rule T { 2 triangles, 4 nodes, tiles }
)";

SourceReader reader_for(const std::string& input) {
  return [input](const std::string& path) {
    if (path == "lib.rules") return Source(path, kLibrary);
    if (path == "fuzz.rules") return Source(path, input);
    throw std::runtime_error(path + ": cannot open: no files are read while fuzzing");
  };
}

void parse_compile(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Source source("fuzz.rules", text);
  Diagnostics diagnostics(&source);
  if (auto sub = compile(source, {}, diagnostics, reader_for(text))) (void)disassemble(*sub);
  (void)diagnostics.format();
  // The same bytes as a facade, whose panels may use the library; meshes are refused like files.
  Diagnostics facade(&source);
  const MeshReader no_meshes = [](const std::string& path) -> std::vector<Face> {
    throw std::runtime_error(path + ": no meshes are read while fuzzing");
  };
  (void)compile_facade(source, {}, facade, no_meshes, reader_for(text));
  (void)facade.format();
}

void compile_run(const std::uint8_t* data, std::size_t size) {
  ByteSource in(data, size);
  Source source("fuzz.rules", generate_rules(in));
  Diagnostics diagnostics(&source);
  auto sub = compile(source, {}, diagnostics, reader_for(source.text()));
  (void)diagnostics.format();
  if (!sub) return;
  const auto counts = predict_counts(*sub, kMaxGenerations, Unmatched::keep);
  int generations = 0;
  while (generations < kMaxGenerations && !counts[generations + 1].overflow &&
         counts[generations + 1].faces <= kMaxFaces)
    ++generations;
  Scheduler scheduler(*sub, [&] { return std::make_unique<Vm>(*sub); }, RunOptions{generations, Unmatched::keep, 2});
  StatsSink stats(*sub, generations, Unmatched::keep);
  scheduler.run(stats);
  const auto result = stats.results(scheduler.seconds_per_generation());
  if (result.back().faces != counts[generations].faces) __builtin_trap();  // the prediction is exact
}

}  // namespace anygeo::fuzz
