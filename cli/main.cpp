// anygeo-run: rule file in, generations out (statistics, OBJ, PLY).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cli/options.hpp"
#include "compiler/compiler.hpp"
#include "compiler/disassembler.hpp"
#include "io/mesh_writers.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/sink_fan.hpp"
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

std::string faces_by_size(const std::array<std::uint64_t, kMaxFaceSize + 1>& counts) {
  static const char* const names[] = {"", "", "", "triangles", "quads", "pentagons", "hexagons", "heptagons", "octagons"};
  std::string out;
  for (int size = 0; size <= kMaxFaceSize; ++size) {
    if (!counts[size]) continue;
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", counts[size],
                       size < 9 ? names[size] : fmt::format("{}-gons", size).c_str());
  }
  return out;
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

  const Format format = format_of(o.output);
  const PredictedCounts predicted = predict_counts(*subdivision, o.generations, o.unmatched).back();
  if (format != Format::none && (predicted.overflow || predicted.faces > o.max_faces)) {
    fmt::print(stderr,
               "anygeo-run: generation {} has {} faces, more than --max-faces {} allows in an output file; "
               "raise --max-faces to write it\n",
               o.generations, predicted.overflow ? std::string("over 2^64") : fmt::format("{}", predicted.faces),
               o.max_faces);
    return 1;
  }
  // Opened before the run, so that an unwritable path fails at once, not after the work.
  std::unique_ptr<AtomicFile> file;
  if (format != Format::none) file = std::make_unique<AtomicFile>(o.output);

  const RunOptions run_options{o.generations, o.unmatched};
  Vm vm(*subdivision);
  Scheduler scheduler(*subdivision, vm, run_options);
  StatsSink stats(*subdivision, o.generations, o.unmatched, o.stats);
  MeshSink mesh(o.generations);
  SinkFan sinks;
  sinks.add(stats);
  if (file) sinks.add(mesh);
  const auto start = std::chrono::steady_clock::now();
  scheduler.run(sinks);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& generations = stats.finish(scheduler.seconds_per_generation());

  if (o.stats) std::fputs(format_stats(generations).c_str(), stdout);
  const GenerationStats& last = generations.back();
  fmt::print("generation {}: {} faces ({}), {} corners, {} nodes, in {:.3f} s\n", o.generations, last.faces,
             faces_by_size(last.faces_by_size), last.corners, last.all_nodes, seconds);
  if (file) {
    const std::string comment = fmt::format("anygeo {} generation {}", o.rule_file, o.generations);
    if (format == Format::obj) write_obj(mesh.mesh(), *file, comment);
    if (format == Format::ply) write_ply(mesh.mesh(), *file, comment);
    fmt::print("wrote {}: {} faces, {} vertices\n", o.output, mesh.mesh().face_count(), mesh.mesh().vertices.size());
  }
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
    fmt::print(stderr, "anygeo-run: {}\n", e.what());
    return 1;
  }
}
