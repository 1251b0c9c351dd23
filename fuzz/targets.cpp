#include "fuzz/targets.hpp"

#include <string>

#include "compiler/compiler.hpp"
#include "compiler/disassembler.hpp"
#include "fuzz/rule_generator.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo::fuzz {

// Runs stay small, so that an input is judged in milliseconds.
constexpr std::uint64_t kMaxFaces = 20000;
constexpr int kMaxGenerations = 4;

void parse_compile(const std::uint8_t* data, std::size_t size) {
  Source source("fuzz.rules", std::string(reinterpret_cast<const char*>(data), size));
  Diagnostics diagnostics(&source);
  if (auto sub = compile(source, {}, diagnostics)) (void)disassemble(*sub);
  (void)diagnostics.format();
}

void compile_run(const std::uint8_t* data, std::size_t size) {
  ByteSource in(data, size);
  Source source("fuzz.rules", generate_rules(in));
  Diagnostics diagnostics(&source);
  auto sub = compile(source, {}, diagnostics);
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
