// Subdivision 43 through the bytecode runtime against the hand-written kernel, under the same
// scheduler, on one thread and on all cores; then the file writers' throughput.
// Runs alternate so both see the same machine noise; medians are printed.
//
//   build/bench/bench_sub43 [repetitions]
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <utility>
#include <vector>

#include "bench/hand_kernel.hpp"
#include "compiler/compiler.hpp"
#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/mesh_sink.hpp"
#include "io/picture.hpp"
#include "io/scene.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

using namespace anygeo;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Counts faces and nothing else, so that the comparison measures the rules, not a sink.
class CountingSink final : public Sink {
 public:
  void consume(int, const FaceBatch&, std::size_t, std::size_t count) override { faces += count; }
  std::unique_ptr<Sink> fork() override { return std::make_unique<CountingSink>(); }
  void join(Sink& part) override { faces += std::exchange(static_cast<CountingSink&>(part).faces, 0); }
  std::uint64_t faces = 0;
};

// Schedulers are made once and reused, as their buffers are: fresh pages are slow here.
double time_run(const Subdivision& sub, Scheduler& scheduler, int generations, bool stats) {
  StatsSink statistics(sub, generations, Unmatched::keep, true);
  CountingSink counting;
  Sink& sink = stats ? static_cast<Sink&>(statistics) : counting;
  const auto start = std::chrono::steady_clock::now();
  scheduler.run(sink);
  return seconds_since(start);
}

void compare(const Subdivision& sub, int threads, int repetitions) {
  for (int g : {8, 9}) {
    Scheduler vm(sub, [&] { return std::make_unique<Vm>(sub); }, RunOptions{g, Unmatched::keep, threads});
    Scheduler hand(sub, [&] { return std::make_unique<bench::HandKernel>(sub); }, RunOptions{g, Unmatched::keep, threads});
    std::vector<double> a, b;
    for (int r = 0; r <= repetitions; ++r) {
      const double ta = time_run(sub, vm, g, false), tb = time_run(sub, hand, g, false);
      if (r == 0) continue;  // the first run warms the buffers
      a.push_back(ta);
      b.push_back(tb);
    }
    fmt::print("{:>8} {:>4} {:>12.2f} {:>12.2f} {:>8.3f}\n", threads, g, median(a) * 1e3, median(b) * 1e3,
               median(a) / median(b));
  }
}

// Writes generation g to `path` with all cores and returns (seconds, bytes).
std::pair<double, std::size_t> time_write(const Subdivision& sub, int g, bool obj, int threads, const std::string& path) {
  Scheduler scheduler(sub, [&] { return std::make_unique<Vm>(sub); }, RunOptions{g, Unmatched::keep, threads});
  const auto start = std::chrono::steady_clock::now();
  AtomicFile file(path);
  MeshInfo info{g, Weld::unit, "bench", {}};
  for (const RuleProgram& r : sub.rules) info.rule_names.push_back(r.name);
  auto sink = obj ? make_obj_sink(file, info) : make_ply_sink(file, info);
  scheduler.run(*sink);
  sink->close();
  const std::size_t bytes = file.size();
  file.commit();
  return {seconds_since(start), bytes};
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
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  fmt::print("Subdivision 43, bytecode VM against the hand-written kernel, {} alternating repetitions, medians\n",
             repetitions);
  fmt::print("{:>8} {:>4} {:>12} {:>12} {:>8}\n", "threads", "g", "vm ms", "hand ms", "vm/hand");
  compare(*sub, 1, repetitions);
  if (cores > 1) compare(*sub, cores, repetitions);

  for (int threads : {1, cores}) {
    Scheduler stats(*sub, [&] { return std::make_unique<Vm>(*sub); }, RunOptions{9, Unmatched::keep, threads});
    std::vector<double> t;
    for (int r = 0; r <= repetitions; ++r) t.push_back(time_run(*sub, stats, 9, true));
    t.erase(t.begin());
    fmt::print("generation 9 with --stats, {} thread{}: {:.1f} ms\n", threads, threads == 1 ? "" : "s",
               median(t) * 1e3);
  }

  // Files go to the page cache (the build directory); each is written three times, median kept.
  const std::string dir = std::filesystem::temp_directory_path().string();
  for (auto [g, obj, threads] : {std::tuple{10, false, cores}, std::tuple{9, true, 1}, std::tuple{9, true, cores}}) {
    std::vector<double> t;
    std::size_t bytes = 0;
    const std::string path = dir + (obj ? "/anygeo-bench.obj" : "/anygeo-bench.ply");
    for (int r = 0; r < 3; ++r) {
      auto [s, b] = time_write(*sub, g, obj, threads, path);
      t.push_back(s);
      bytes = b;
      std::filesystem::remove(path);
    }
    fmt::print("generation {} {} with {} thread{}: {:.0f} MB in {:.2f} s, {:.2f} GB/s\n", g, obj ? "OBJ" : "PLY",
               threads, threads == 1 ? "" : "s", bytes / 1e6, median(t), bytes / median(t) / 1e9);
  }
  // Generation 7 rendered to a 2000-pixel PNG, as the README's pictures are made.
  {
    Scheduler scheduler(*sub, [&] { return std::make_unique<Vm>(*sub); }, RunOptions{7, Unmatched::keep, cores});
    std::vector<double> t;
    for (int r = 0; r < 3; ++r) {
      const auto start = std::chrono::steady_clock::now();
      SceneSink scene(7);
      scheduler.run(scene);
      const Coloring coloring(ColorBy::size, scene.scene(), *sub);
      AtomicFile file(dir + "/anygeo-bench.png");
      write_png(scene.scene(), coloring, View{25, 30, false}, PictureStyle{2000, 1500, false, true, "bench"}, file);
      file.commit();
      t.push_back(seconds_since(start));
      std::filesystem::remove(dir + "/anygeo-bench.png");
    }
    fmt::print("generation 7 (190,696 faces) to a 2000x1500 PNG: {:.2f} s\n", median(t));
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print("peak memory: {} MB\n", usage.ru_maxrss / 1024);
}
