// Subdivision 43 at generations 8 and 9: the bytecode runtime against the hand-written kernel,
// under the same scheduler, counting faces as they stream past (the work of `anygeo-run -g N`).
// Runs alternate so both see the same machine noise; the medians and their ratio are printed.
//
//   build/bench/bench_sub43 [repetitions]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <vector>

#include "bench/hand_kernel.hpp"
#include "compiler/compiler.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

using namespace anygeo;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Result {
  double seconds;
  std::uint64_t faces;
};

// The scheduler is reused across runs, as its buffers are: fresh pages are slow on these machines.
Result time_run(const Subdivision& sub, Scheduler& scheduler, int generations, bool geometry) {
  StatsSink stats(sub, generations, Unmatched::keep, geometry);
  const auto start = std::chrono::steady_clock::now();
  scheduler.run(stats);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {seconds, stats.generations().back().faces};
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 15;
  const Source source = Source::read_file(std::string(ANYGEO_SOURCE_DIR) + "/rules/q12_t9_p2_o10.rules");
  Diagnostics diagnostics(&source);
  const auto sub = compile(source, {}, diagnostics);
  if (!sub) {
    fmt::print(stderr, "{}", diagnostics.format());
    return 1;
  }
  Vm vm(*sub);
  bench::HandKernel hand;
  fmt::print("Subdivision 43, one thread, {} alternating repetitions, medians\n", repetitions);
  fmt::print("{:>4} {:>10} {:>12} {:>12} {:>8}\n", "g", "faces", "vm ms", "hand ms", "vm/hand");
  for (int g : {8, 9}) {
    Scheduler vm_scheduler(*sub, vm, RunOptions{g}), hand_scheduler(*sub, hand, RunOptions{g});
    std::vector<double> vm_times, hand_times;
    std::uint64_t faces = 0;
    for (int r = 0; r < repetitions + 1; ++r) {
      const Result a = time_run(*sub, vm_scheduler, g, false);
      const Result b = time_run(*sub, hand_scheduler, g, false);
      if (a.faces != b.faces) {
        fmt::print(stderr, "face counts differ: vm {} hand {}\n", a.faces, b.faces);
        return 1;
      }
      faces = a.faces;
      if (r == 0) continue;  // the first run warms the buffers
      vm_times.push_back(a.seconds);
      hand_times.push_back(b.seconds);
    }
    fmt::print("{:>4} {:>10} {:>12.2f} {:>12.2f} {:>8.3f}\n", g, faces, median(vm_times) * 1e3,
               median(hand_times) * 1e3, median(vm_times) / median(hand_times));
  }
  Scheduler stats_scheduler(*sub, vm, RunOptions{9});
  std::vector<double> stats_times;
  for (int r = 0; r < repetitions + 1; ++r) stats_times.push_back(time_run(*sub, stats_scheduler, 9, true).seconds);
  stats_times.erase(stats_times.begin());
  fmt::print("generation 9 with --stats (area, perimeter, jaggedness of every face): {:.1f} ms\n",
             median(stats_times) * 1e3);
}
