// What rules that choose cost: Subdivision 43 as it is against the same rules with a guard that
// holds everywhere (`when generation >= 0`, which no compiler folds: the guard's evaluation is
// the whole difference); with a guard of chance that holds everywhere (`when random < 2`: the
// faces' paths kept and hashed, and the guard, but no partition); and with every rule split 50/50
// by chance between two copies of it (`when random < 0.5`: every batch is partitioned and each
// part run), per output face. Targets (issue 28): the split at most 1.45x, a guard that always
// holds 1.10x. Runs alternate so all see the same machine noise; medians are printed.
//
//   build/bench/bench_choices [repetitions] [generation]
//   build/bench/bench_choices --only VARIANT GENERATION THREADS REPETITIONS   (for a profiler)
//
// VARIANT is the variant's number in the table, 0 to 3.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <thread>
#include <vector>

#include "api/anygeo.hpp"
#include "bench/measure.hpp"
#include "bench/plugins/counting_sink.hpp"
#include "bench/plugins/hand_guards.hpp"

using namespace anygeo;
using bench::CountingSink;
using bench::median;
using bench::rules_only;
using bench::seconds_since;

namespace {

struct Variant {
  const char* name;
  Program program;
  std::vector<double> seconds;
  std::uint64_t faces = 0;
};

void compare(std::vector<Variant>& variants, int generation, int threads, int repetitions) {
  std::vector<Plan> plans;
  for (Variant& v : variants) {
    v.seconds.clear();
    plans.push_back(plan(v.program, rules_only(generation, threads)));
  }
  for (int r = 0; r <= repetitions; ++r)
    for (std::size_t i = 0; i < variants.size(); ++i) {
      CountingSink sink;
      const auto start = std::chrono::steady_clock::now();
      execute(plans[i], {&sink});
      const double t = seconds_since(start);
      variants[i].faces = sink.faces;
      if (r > 0) variants[i].seconds.push_back(t);  // the first run warms the buffers
    }
  const double base = median(variants[0].seconds) / static_cast<double>(variants[0].faces);
  for (const Variant& v : variants) {
    const double per_face = median(v.seconds) / static_cast<double>(v.faces);
    fmt::print("{:>8} {:>4} {:<28} {:>10.2f} {:>10} {:>9.2f} {:>8.3f}\n", threads, generation, v.name,
               median(v.seconds) * 1e3, v.faces, per_face * 1e9, per_face / base);
  }
}

void profile_one(const Variant& v, int generation, int threads, int repetitions) {
  Plan one = plan(v.program, rules_only(generation, threads));
  std::vector<double> t;
  for (int r = 0; r < std::max(1, repetitions); ++r) {
    CountingSink sink;
    const auto start = std::chrono::steady_clock::now();
    execute(one, {&sink});
    t.push_back(seconds_since(start));
  }
  fmt::print("{} alone, generation {}, {} thread(s): {:.2f} ms (median of {})\n", v.name, generation, threads,
             median(t) * 1e3, t.size());
}

}  // namespace

int main(int argc, char** argv) {
  const bool only = argc > 1 && std::string_view(argv[1]) == "--only";
  if (only && argc != 6) {
    fmt::print(stderr, "usage: bench_choices --only VARIANT GENERATION THREADS REPETITIONS\n");
    return 2;
  }
  const int repetitions = argc > 1 && !only ? std::atoi(argv[1]) : 11;
  const int generation = argc > 2 && !only ? std::atoi(argv[2]) : 9;
  const Compilation<Program> compiled = compile_file(std::string(ANYGEO_SOURCE_DIR) + "/rules/q12_t9_p2_o10.rules");
  if (!compiled.value) {
    fmt::print(stderr, "{}", compiled.text);
    return 1;
  }
  const Program& sub43 = *compiled.value;
  std::vector<Variant> variants;
  variants.push_back({"as it is", sub43, {}});
  variants.push_back({"when generation >= 0", bench::variant(sub43, bench::with_generation_guards), {}});
  variants.push_back({"random < 2", bench::variant(sub43, bench::with_random_guards), {}});
  variants.push_back({"random < 0.5, two copies", bench::variant(sub43, bench::with_random_split), {}});
  if (only) {
    const auto k = static_cast<std::size_t>(std::atoi(argv[2]));
    if (k >= variants.size()) {
      fmt::print(stderr, "bench_choices: --only takes a variant from 0 to {}, not {}\n", variants.size() - 1, argv[2]);
      return 2;
    }
    profile_one(variants[k], std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
    return 0;
  }
  fmt::print("Subdivision 43 with choices, {} alternating repetitions, medians\n", repetitions);
  fmt::print("{:>8} {:>4} {:<28} {:>10} {:>10} {:>9} {:>8}\n", "threads", "g", "variant", "ms", "faces", "ns/face",
             "ratio");
  compare(variants, generation, 1, repetitions);
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  if (cores > 1) compare(variants, generation, cores, repetitions);
}
