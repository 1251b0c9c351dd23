// Subdivision 43 through the bytecode runtime against the hand-written kernel, under the same
// scheduler, on one thread and on all cores; then statistics, a picture and cancelling.
// Runs alternate so both see the same machine noise; medians are printed.
//
//   build/bench/bench_sub43 [repetitions]
//   build/bench/bench_sub43 --only vm|hand GENERATION THREADS REPETITIONS
//
// The second form runs one side alone, for a profiler to count its instructions and misses:
//   valgrind --tool=cachegrind --toggle-collect='*::expand*' build/bench/bench_sub43 --only vm 8 1 1
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "api/anygeo.hpp"
#include "bench/measure.hpp"
#include "bench/plugins/counting_sink.hpp"
#include "bench/plugins/hand_kernel.hpp"

using namespace anygeo;
using bench::CountingSink;
using bench::median;
using bench::seconds_since;

namespace {

// Plans are made once and executed again, keeping their buffers: fresh pages are slow here.
double time_run(Plan& plan, Sink* sink) {
  const auto start = std::chrono::steady_clock::now();
  execute(plan, {sink});
  return seconds_since(start);
}

RunSettings settings(int generations, int threads) {
  RunSettings s;
  s.generations = generations;
  s.threads = threads;
  return s;
}

// Counting only, so that the comparison measures the rules, not a sink.
RunSettings rules_only(int generations, int threads, KernelFactory kernel = {}) {
  RunSettings s = settings(generations, threads);
  s.statistics = false;
  s.kernel = std::move(kernel);
  return s;
}

KernelFactory hand_kernel() {
  return [](const Subdivision& sub) { return std::make_unique<bench::HandKernel>(sub); };
}

int profile_one_side(const Program& program, std::string_view side, int generation, int threads, int repetitions) {
  if (side != "vm" && side != "hand") {
    fmt::print(stderr, "bench_sub43: --only takes vm or hand, not {}\n", side);
    return 2;
  }
  Plan one = plan(program, rules_only(generation, threads, side == "hand" ? hand_kernel() : KernelFactory{}));
  std::vector<double> t;
  for (int r = 0; r < std::max(1, repetitions); ++r) {
    CountingSink sink;
    t.push_back(time_run(one, &sink));
  }
  fmt::print("{} alone, generation {}, {} thread(s): {:.2f} ms (median of {})\n", side, generation, threads,
             median(t) * 1e3, t.size());
  return 0;
}

// Returns the VM's median for generation 9, the bare run the statistics are measured against.
double compare(const Program& program, int threads, int repetitions) {
  double bare = 0;
  for (int g : {8, 9}) {
    Plan vm = plan(program, rules_only(g, threads));
    Plan hand = plan(program, rules_only(g, threads, hand_kernel()));
    std::vector<double> a, b;
    for (int r = 0; r <= repetitions; ++r) {
      CountingSink ca, cb;
      const double ta = time_run(vm, &ca), tb = time_run(hand, &cb);
      if (r == 0) continue;  // the first run warms the buffers
      a.push_back(ta);
      b.push_back(tb);
    }
    fmt::print("{:>8} {:>4} {:>12.2f} {:>12.2f} {:>8.3f}\n", threads, g, median(a) * 1e3, median(b) * 1e3,
               median(a) / median(b));
    bare = median(a);
  }
  return bare;
}

}  // namespace

int main(int argc, char** argv) {
  const bool only = argc > 1 && std::string_view(argv[1]) == "--only";
  if (only && argc != 6) {
    fmt::print(stderr, "usage: bench_sub43 --only vm|hand GENERATION THREADS REPETITIONS\n");
    return 2;
  }
  const int repetitions = argc > 1 && !only ? std::atoi(argv[1]) : 15;
  const Compilation<Program> compiled = compile_file(std::string(ANYGEO_SOURCE_DIR) + "/rules/q12_t9_p2_o10.rules");
  if (!compiled.value) {
    fmt::print(stderr, "{}", compiled.text);
    return 1;
  }
  const Program& program = *compiled.value;
  if (only) return profile_one_side(program, argv[2], std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  fmt::print("Subdivision 43, bytecode VM against the hand-written kernel, {} alternating repetitions, medians\n",
             repetitions);
  fmt::print("{:>8} {:>4} {:>12} {:>12} {:>8}\n", "threads", "g", "vm ms", "hand ms", "vm/hand");
  double bare[2] = {compare(program, 1, repetitions), 0};
  if (cores > 1) bare[1] = compare(program, cores, repetitions);

  for (int threads : {1, cores}) {
    Plan stats = plan(program, settings(9, threads));
    std::vector<double> t;
    for (int r = 0; r <= repetitions; ++r) t.push_back(time_run(stats, nullptr));
    t.erase(t.begin());
    const double against = bare[threads == 1 ? 0 : 1];
    fmt::print("generation 9 with --stats, {} thread{}: {:.1f} ms, {:.2f} x the bare generation\n", threads,
               threads == 1 ? "" : "s", median(t) * 1e3, against > 0 ? median(t) / against : 0.0);
  }

  // Files go to the page cache (the temporary directory); the mesh writers' own benchmark is
  // bench_writers, against dd.
  const std::string dir = std::filesystem::temp_directory_path().string();
  // Generation 7 rendered to a 2000-pixel PNG, as the README's pictures are made.
  {
    std::vector<double> t;
    WriterSettings png;
    png.picture = PictureStyle{2000, 1500, false, true, "bench"};
    const std::string path = dir + "/anygeo-bench.png";
    for (int r = 0; r < 3; ++r) {
      const auto start = std::chrono::steady_clock::now();
      Writer writer(path, program.rule_names(), 7, png);
      run(program, rules_only(7, cores), &writer.sink());
      writer.commit();
      t.push_back(seconds_since(start));
      std::filesystem::remove(path);
    }
    fmt::print("generation 7 (190,696 faces) to a 2000x1500 PNG: {:.2f} s\n", median(t));
  }
  // How long a run takes to stop once its cancel flag is set (a live view's edit, Ctrl-C).
  {
    std::vector<double> t;
    for (int r = 0; r < 5; ++r) {
      std::atomic<bool> cancel = false;
      RunSettings deep = rules_only(11, cores);
      deep.cancel = &cancel;
      CountingSink sink;
      std::chrono::steady_clock::time_point set;
      std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        set = std::chrono::steady_clock::now();
        cancel = true;
      });
      run(program, deep, &sink);
      const auto returned = std::chrono::steady_clock::now();
      stopper.join();
      t.push_back(std::chrono::duration<double>(returned - set).count());
    }
    fmt::print("generation 11 cancelled 50 ms in: returns {:.2f} ms after the flag is set\n", median(t) * 1e3);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print("peak memory: {} MB\n", usage.ru_maxrss / 1024);
}
