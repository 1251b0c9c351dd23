// anygeo-run: rule file in, generations out (statistics, counts, OBJ, PLY).
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "compiler/compiler.hpp"
#include "compiler/disassembler.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_sink.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/sink_pair.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo::cli {
namespace {

enum class Format { none, obj, ply };

Format format_of(const std::string& path) {
  auto ends_with = [&](const char* ext) { return path.size() > 4 && path.ends_with(ext); };
  if (path.empty()) return Format::none;
  if (ends_with(".obj")) return Format::obj;
  if (ends_with(".ply")) return Format::ply;
  throw std::runtime_error(path + ": unknown output format; the formats are .obj and .ply");
}

const char* size_name(int size) {
  static const char* const names[] = {"", "", "", "triangles", "quads", "pentagons", "hexagons", "heptagons", "octagons"};
  return size < 9 ? names[size] : nullptr;
}

template <typename Counts>
std::string faces_by_size(const Counts& counts, bool grouped = false) {
  std::string out;
  for (int size = 0; size <= kMaxFaceSize; ++size) {
    if (!counts[size]) continue;
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", to_string(counts[size], grouped),
                       size_name(size) ? size_name(size) : fmt::format("{}-gons", size).c_str());
  }
  return out;
}

// Bytes per corner of Subdivision 43's files with unit welding, measured (OBJ at generation 9:
// 534 MB, PLY at generation 10: 1235 MB): good enough to say "about".
constexpr double kObjBytesPerCorner = 22.9;
constexpr double kPlyBytesPerCorner = 9.2;

std::string gigabytes(double bytes) {
  return bytes >= 1e9 ? fmt::format("{:.1f} GB", bytes / 1e9) : fmt::format("{:.0f} MB", bytes / 1e6);
}

int print_counts(const Subdivision& subdivision, const Options& o) {
  const auto counts = predict_counts(subdivision, o.generations, o.unmatched);
  for (std::size_t g = 0; g < counts.size(); ++g) {
    if (counts[g].overflow) {
      fmt::print("generation {}: more than 2^128 faces; the count stops here\n", g);
      return 0;
    }
    fmt::print("generation {}: {} faces ({}), {} corners\n", g, to_string(counts[g].faces, true),
               faces_by_size(counts[g].by_size, true), to_string(counts[g].corners, true));
  }
  return 0;
}

int run(const Options& o) {
  const Source source = Source::read_file(o.rule_file);
  Diagnostics diagnostics(&source);
  std::optional<Subdivision> subdivision = compile(source, o.defines, diagnostics);
  std::fputs(diagnostics.format().c_str(), stderr);
  if (!subdivision) {
    fmt::print(stderr, "{} error{} in {}\n", diagnostics.error_count(), diagnostics.error_count() == 1 ? "" : "s",
               o.rule_file);
    return 1;
  }
  if (o.dump) std::fputs(disassemble(*subdivision).c_str(), stdout);
  if (o.count) return print_counts(*subdivision, o);
  if (o.generations > kMaxRunGenerations) {
    fmt::print(stderr, "anygeo-run: a run goes to generation {} at most; --count gives the counts of any generation\n",
               kMaxRunGenerations);
    return 1;
  }

  const Format format = format_of(o.output);
  const PredictedCounts predicted = predict_counts(*subdivision, o.generations, o.unmatched).back();
  if (predicted.overflow || predicted.faces > (Count(1) << 63)) {
    fmt::print(stderr, "anygeo-run: generation {} has more than 2^63 faces; no run can count them\n", o.generations);
    return 1;
  }
  const std::string total = to_string(predicted.faces, true);
  if (format != Format::none && predicted.faces > o.max_faces) {
    fmt::print(stderr,
               "anygeo-run: generation {} has {} faces, more than --max-faces {} allows in an output file "
               "(about {}); raise --max-faces to write it\n",
               o.generations, total, o.max_faces,
               gigabytes(static_cast<double>(predicted.corners) *
                         (format == Format::obj ? kObjBytesPerCorner : kPlyBytesPerCorner)));
    return 1;
  }
  const bool big = predicted.faces >= 10'000'000;
  if (big || format != Format::none) {
    std::string file;
    if (format == Format::obj) file = fmt::format(", about {} of OBJ", gigabytes(predicted.corners * kObjBytesPerCorner));
    if (format == Format::ply) file = fmt::format(", about {} of PLY", gigabytes(predicted.corners * kPlyBytesPerCorner));
    fmt::print(stderr, "generation {}: {} faces, {} of positions{}\n", o.generations, total,
               gigabytes(static_cast<double>(predicted.corners) * 12), file);
  }

  // Opened before the run, so that an unwritable path fails at once, not after the work.
  std::unique_ptr<AtomicFile> file;
  std::unique_ptr<MeshSink> mesh;
  const std::string comment = fmt::format("anygeo {} generation {}", o.rule_file, o.generations);
  if (format != Format::none) {
    file = std::make_unique<AtomicFile>(o.output);
    mesh = format == Format::obj ? make_obj_sink(*file, o.generations, o.weld, comment)
                                 : make_ply_sink(*file, o.generations, o.weld, comment);
  }

  Scheduler scheduler(
      *subdivision, [&] { return std::make_unique<Vm>(*subdivision); },
      RunOptions{o.generations, o.unmatched, o.threads, o.units_per_task});
  StatsSink stats(*subdivision, o.generations, o.unmatched, o.stats);
  SinkPair sinks(stats, mesh.get());
  Progress progress(predicted.faces, stderr_is_terminal());
  const auto start = std::chrono::steady_clock::now();
  scheduler.run(sinks, [&](std::uint64_t done) { progress.update(done); });
  progress.finish();
  if (mesh) {
    mesh->close();
    file->commit();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto generations = stats.finish(scheduler.seconds_per_generation());

  if (o.stats) std::fputs(format_stats(generations).c_str(), stdout);
  const GenerationStats& last = generations.back();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print("generation {}: {} faces ({}), {} corners, {} nodes, in {:.3f} s, peak memory {} MB\n", o.generations,
             last.faces, faces_by_size(last.faces_by_size), last.corners, last.all_nodes, seconds,
             usage.ru_maxrss / 1024);
  if (mesh) fmt::print("wrote {}: {} faces, {} vertices\n", o.output, mesh->face_count(), mesh->vertex_count());
  return 0;
}

}  // namespace
}  // namespace anygeo::cli

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = anygeo::cli::parse_options(argc, argv, exit_code);
  if (!options) return exit_code;
  try {
    return anygeo::cli::run(*options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "\nanygeo-run: {}\n", e.what());
    return 1;
  }
}
