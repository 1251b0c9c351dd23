// anygeo-run: a rule file or a facade in; statistics, counts, checks, OBJ, PLY, DXF, GLB, SVG, PNG, sheets out.
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cli/check.hpp"
#include "cli/describe.hpp"
#include "cli/facade_run.hpp"
#include "cli/formats.hpp"
#include "cli/options.hpp"
#include "cli/output.hpp"
#include "cli/progress.hpp"
#include "compiler/compiler.hpp"
#include "compiler/disassembler.hpp"
#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/mesh_reader.hpp"
#include "io/picture.hpp"
#include "io/scene.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/placing_sink.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/sink_pair.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo::cli {
namespace {

int print_counts(const Subdivision& subdivision, const Options& o) {
  const auto counts = predict_counts(subdivision, o.generations, o.unmatched);
  for (std::size_t g = 0; g < counts.size(); ++g) {
    if (counts[g].overflow) {
      fmt::print("generation {}: more than 2^128 faces; the count stops here\n", g);
      return 0;
    }
    fmt::print("generation {}: {} face{} ({}), {} corners\n", g, to_string(counts[g].faces, true),
               counts[g].faces == 1 ? "" : "s",
               faces_by_size(counts[g].by_size, true), to_string(counts[g].corners, true));
  }
  return 0;
}

std::string picture_title(const Options& o, int generation, std::size_t faces) {
  return fmt::format("{}, generation {}, {} faces", o.rule_file, generation, to_string(faces, true));
}

// --start and --frame: the start faces, and where each one's descendants go. Without face frames
// nothing moves, and the placements are empty.
std::vector<Placement> place_start(Subdivision& subdivision, const Options& o) {
  if (!o.start_mesh.empty()) subdivision.start = read_mesh(o.start_mesh);
  std::vector<Placement> placements;
  if (o.relief && !o.face_frames) {
    const Placement frame = direction_frame(*o.relief);
    for (Face& face : subdivision.start)
      for (auto& corner : face) corner = unturn(frame, corner);
    placements.assign(subdivision.start.size(), frame);
    return placements;
  }
  if (!o.face_frames) return placements;
  for (Face& face : subdivision.start) {
    Face local;
    placements.push_back(face_frame(face, local));
    face = std::move(local);
  }
  return placements;
}

// The sink that outputs go through: `output` itself, or a PlacingSink in front of it.
Sink* placed(Sink* output, const std::vector<Placement>& placements, int generation,
             std::unique_ptr<PlacingSink>& holder) {
  if (!output || placements.empty()) return output;
  holder = std::make_unique<PlacingSink>(*output, placements, generation, generation, Renumbering{});
  return holder.get();
}

// --sheet A-B: each generation run on its own, drawn side by side.
int contact_sheet(const Subdivision& subdivision, const Options& o, Format format,
                  const std::vector<Placement>& placements) {
  if (format != Format::png) {
    fmt::print(stderr, "anygeo-run: --sheet draws a PNG: give -o SHEET.png\n");
    return 2;
  }
  const auto counts = predict_counts(subdivision, o.sheet_last, o.unmatched);
  for (int g = o.sheet_first; g <= o.sheet_last; ++g)
    if (counts[g].faces > o.max_faces) {
      fmt::print(stderr, "anygeo-run: generation {} has {} faces, more than --max-faces {}; raise it to draw them\n", g,
                 to_string(counts[g].faces, true), o.max_faces);
      return 1;
    }
  AtomicFile file(o.output);
  std::vector<std::unique_ptr<SceneSink>> scenes;
  std::vector<std::unique_ptr<Coloring>> colorings;
  std::vector<SheetTile> tiles;
  for (int g = o.sheet_first; g <= o.sheet_last; ++g) {
    scenes.push_back(std::make_unique<SceneSink>(g, needs_measures(parse_color_by(o.color_by))));
    std::unique_ptr<PlacingSink> holder;
    Scheduler(subdivision, [&] { return std::make_unique<Vm>(subdivision); },
              RunOptions{g, o.unmatched, o.threads, o.units_per_task})
        .run(*placed(scenes.back().get(), placements, g, holder));
    colorings.push_back(std::make_unique<Coloring>(parse_color_by(o.color_by), scenes.back()->scene(), subdivision));
    tiles.push_back({&scenes.back()->scene(), colorings.back().get()});
  }
  PictureStyle style = o.picture;
  style.title = fmt::format("{}: generations {} to {}", o.rule_file, o.sheet_first, o.sheet_last);
  write_contact_sheet(tiles, o.view, style, file);
  file.commit();
  fmt::print("wrote {}: generations {} to {}\n", o.output, o.sheet_first, o.sheet_last);
  return 0;
}

int run(const Options& o) {
  if (is_facade_file(o.rule_file)) return run_facade(o);
  const Source source = Source::read_file(o.rule_file);
  Diagnostics diagnostics(&source);
  std::optional<Subdivision> subdivision = compile(source, o.defines, diagnostics);
  std::fputs(diagnostics.format().c_str(), stderr);
  if (!subdivision) {
    print_error_count(diagnostics.error_count(), o.rule_file);
    return 1;
  }
  const std::vector<Placement> placements = place_start(*subdivision, o);
  if (o.dump) std::fputs(disassemble(*subdivision).c_str(), stdout);
  if (o.check) return check_expectations(*subdivision, o.max_faces, o.threads);
  if (o.count) return print_counts(*subdivision, o);
  if (o.generations > kMaxRunGenerations) {
    fmt::print(stderr, "anygeo-run: a run goes to generation {} at most; --count gives the counts of any generation\n",
               kMaxRunGenerations);
    return 1;
  }

  const Format format = format_of(o.output);
  if (o.sheet_first >= 0) return contact_sheet(*subdivision, o, format, placements);
  const PredictedCounts predicted = predict_counts(*subdivision, o.generations, o.unmatched).back();
  if (predicted.overflow || predicted.faces > (Count(1) << 63)) {
    fmt::print(stderr, "anygeo-run: generation {} has more than 2^63 faces; no run can count them\n", o.generations);
    return 1;
  }
  const std::string total = to_string(predicted.faces, true);
  const double file_bytes = static_cast<double>(predicted.corners) * bytes_per_corner(format);
  if (format != Format::none && predicted.faces > o.max_faces) {
    fmt::print(stderr,
               "anygeo-run: generation {} has {} faces, more than --max-faces {} allows in an output file{}; "
               "raise --max-faces to write it\n",
               o.generations, total, o.max_faces,
               file_bytes > 0 ? fmt::format(" (about {})", gigabytes(file_bytes)) : std::string());
    return 1;
  }
  if (predicted.faces >= 10'000'000 || format != Format::none) {
    fmt::print(stderr, "generation {}: {} faces, {} of positions{}\n", o.generations, total,
               gigabytes(static_cast<double>(predicted.corners) * 12),
               file_bytes > 0 ? fmt::format(", about {} of {}", gigabytes(file_bytes), format_name(format)) : std::string());
  }

  // Opened before the run, so that an unwritable path fails at once, not after the work.
  Output output(o, format, *subdivision, o.generations, picture_title(o, o.generations, static_cast<std::size_t>(predicted.faces)));
  Scheduler scheduler(
      *subdivision, [&] { return std::make_unique<Vm>(*subdivision); },
      RunOptions{o.generations, o.unmatched, o.threads, o.units_per_task});
  StatsSink stats(*subdivision, o.generations, o.unmatched, o.stats);
  std::unique_ptr<PlacingSink> placing;
  SinkPair sinks(stats, placed(output.sink(), placements, o.generations, placing));
  Progress progress(predicted.faces, stderr_is_terminal());
  const auto start = std::chrono::steady_clock::now();
  scheduler.run(sinks, [&](std::uint64_t done) { progress.update(done); });
  progress.finish();
  output.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto generations = stats.results(scheduler.seconds_per_generation());

  if (o.stats) std::fputs(format_stats(generations).c_str(), stdout);
  std::fputs(non_finite_warnings(generations, *subdivision).c_str(), stderr);
  const GenerationStats& last = generations.back();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print("generation {}: {} face{} ({}), {} corners, {} nodes, in {:.3f} s, peak memory {} MB\n", o.generations,
             last.faces, last.faces == 1 ? "" : "s", faces_by_size(last.faces_by_size), last.corners, last.all_nodes, seconds,
             usage.ru_maxrss / 1024);
  output.report();
  return 0;
}

}  // namespace
}  // namespace anygeo::cli

int main(int argc, char** argv) {
  anygeo::AtomicFile::remove_temporaries_on_signals();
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
