// The file writers against `dd`: each writes a large run of Subdivision 43, then the same number
// of bytes is written the way dd writes them (1 MiB write() calls from one buffer to a new file,
// then close and rename, as an AtomicFile commits), in the same repetition, so both see the same
// page cache. Writer and dd alternate; medians of the times and of the per-repetition ratio
// (dd's time over the writer's: 1.0 is the disk's pace) are printed.
//
//   build/bench/bench_writers [repetitions] [case...]
//   cases: ply obj1 obj2 dxf glb, and unwelded (--weld none) ply-none1 ply-none2 obj-none1 obj-none2
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "api/anygeo.hpp"
#include "bench/measure.hpp"
#include "bench/plugins/counting_sink.hpp"

using namespace anygeo;
using bench::CountingSink;
using bench::median;
using bench::rules_only;
using bench::seconds_since;

namespace {

// What dd does: a fresh file, large writes of one buffer, close; then the rename of a commit.
double time_dd(std::size_t bytes, const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  const std::string temporary = path + ".dd-tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) throw std::runtime_error("cannot create " + temporary);
  std::vector<char> buffer(1 << 20, 'x');
  for (std::size_t done = 0; done < bytes;) {
    const ssize_t n = ::write(fd, buffer.data(), std::min(buffer.size(), bytes - done));
    if (n <= 0) throw std::runtime_error("cannot write " + temporary);
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  std::rename(temporary.c_str(), path.c_str());
  return seconds_since(start);
}

// Processor seconds of the process so far, in user space and in the kernel (all threads).
std::pair<double, double> processor_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return {usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6, usage.ru_stime.tv_sec + usage.ru_stime.tv_usec * 1e-6};
}

struct Case {
  const char* name;
  const char* extension;
  int generation;
  int threads;
  Weld weld = Weld::unit;
};

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  std::vector<std::string> wanted(argv + std::min(argc, 2), argv + argc);
  const Compilation<Program> compiled = compile_file(std::string(ANYGEO_SOURCE_DIR) + "/rules/q12_t9_p2_o10.rules");
  if (!compiled.value) {
    fmt::print(stderr, "{}", compiled.text);
    return 1;
  }
  const Program& program = *compiled.value;
  const std::vector<Case> cases{{"ply", "ply", 10, cores},
                                {"obj1", "obj", 9, 1},
                                {"obj2", "obj", 9, cores},
                                {"dxf", "dxf", 6, cores},
                                {"glb", "glb", 8, cores},
                                {"ply-none1", "ply", 10, 1, Weld::none},
                                {"ply-none2", "ply", 10, cores, Weld::none},
                                {"obj-none1", "obj", 9, 1, Weld::none},
                                {"obj-none2", "obj", 9, cores, Weld::none}};
  const std::string dir = std::filesystem::temp_directory_path().string();
  fmt::print("Writers against dd in the same run (page cache of {}), {} repetitions, medians\n", dir, repetitions);
  fmt::print("{:>9} {:>3} {:>7} {:>8} {:>7} {:>8} {:>7} {:>7} {:>7} {:>9} {:>6}\n", "case", "g", "threads", "MB",
             "run s", "writer s", "user s", "sys s", "dd s", "dd/writer", "GB/s");
  for (const Case& c : cases) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.name) == wanted.end()) continue;
    const std::string path = fmt::format("{}/anygeo-bench-writer.{}", dir, c.extension);
    std::vector<double> generation, writer, user, system, dd, ratio;
    std::size_t bytes = 0;
    for (int r = 0; r < repetitions; ++r) {
      auto start = std::chrono::steady_clock::now();
      CountingSink counting;
      run(program, rules_only(c.generation, c.threads), &counting);
      generation.push_back(seconds_since(start));

      start = std::chrono::steady_clock::now();
      const auto [user_before, system_before] = processor_seconds();
      {
        WriterSettings settings;
        settings.weld = c.weld;
        Plan p = plan(program, rules_only(c.generation, c.threads));
        Writer w(path, p, settings);  // as anygeo-run writes it
        execute(p, {&w.sink()});
        w.commit();
      }
      writer.push_back(seconds_since(start));
      const auto [user_after, system_after] = processor_seconds();
      user.push_back(user_after - user_before);
      system.push_back(system_after - system_before);
      bytes = static_cast<std::size_t>(std::filesystem::file_size(path));
      std::filesystem::remove(path);

      dd.push_back(time_dd(bytes, path));
      std::filesystem::remove(path);
      ratio.push_back(dd.back() / writer.back());
    }
    fmt::print("{:>9} {:>3} {:>7} {:>8.0f} {:>7.3f} {:>8.3f} {:>7.3f} {:>7.3f} {:>7.3f} {:>9.2f} {:>6.2f}\n", c.name,
               c.generation, c.threads, bytes / 1e6, median(generation), median(writer), median(user), median(system),
               median(dd), median(ratio), bytes / median(writer) / 1e9);
  }
}
