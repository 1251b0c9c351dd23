#include "fuzz/targets.hpp"

#include <stdexcept>
#include <string>

#include "api/anygeo.hpp"
#include "fuzz/rule_generator.hpp"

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
    if (path == "lib.rules") return std::string(kLibrary);
    if (path == "fuzz.rules") return input;
    throw std::runtime_error(path + ": cannot open: no files are read while fuzzing");
  };
}

void parse_compile(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (auto compiled = compile_text("fuzz.rules", text, {}, reader_for(text)); compiled.value)
    (void)disassemble(*compiled.value);
  // The same bytes as a facade, whose panels may use the library; meshes are refused like files.
  const MeshReader no_meshes = [](const std::string& path) -> std::vector<Face> {
    throw std::runtime_error(path + ": no meshes are read while fuzzing");
  };
  (void)compile_facade_text("fuzz.rules", text, {}, reader_for(text), no_meshes);
}

void compile_run(const std::uint8_t* data, std::size_t size) {
  ByteSource in(data, size);
  const std::string text = generate_rules(in);
  const auto compiled = compile_text("fuzz.rules", text, {}, reader_for(text));
  if (!compiled.value) return;
  RunSettings settings;
  settings.generations = kMaxGenerations;
  settings.threads = 2;
  const auto counts = predict(*compiled.value, settings);
  settings.generations = 0;
  while (settings.generations < kMaxGenerations && !counts[settings.generations + 1].overflow &&
         counts[settings.generations + 1].faces <= kMaxFaces)
    ++settings.generations;
  settings.seed = in.pick(3);
  const RunReport result = run(*compiled.value, settings);
  // The prediction is exact, or (where faces choose by their geometry or by chance) a bound.
  const PredictedCounts& predicted = counts[settings.generations];
  const Count faces = result.generations.back().faces;
  if (predicted.exact ? faces != predicted.faces : faces > predicted.faces) __builtin_trap();
  // A mean over seeds is between none and the bound (which rounding may touch).
  if (predicted.expected && !(predicted.expected->faces >= 0 &&
                              predicted.expected->faces <= static_cast<double>(predicted.faces) * (1 + 1e-9)))
    __builtin_trap();
  // Chance is a hash of the face's path, not of the thread that ran it.
  if (!predicted.exact) {
    settings.threads = 1;
    if (run(*compiled.value, settings).generations.back().faces != faces) __builtin_trap();
  }
}

}  // namespace anygeo::fuzz
