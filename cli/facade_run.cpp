#include "cli/facade_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>

#include "cli/describe.hpp"
#include "cli/output.hpp"
#include "compiler/facade.hpp"
#include "io/mesh_reader.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/placing_sink.hpp"
#include "runtime/scheduler.hpp"
#include "runtime/sink_pair.hpp"
#include "runtime/stats.hpp"
#include "runtime/vm.hpp"

namespace anygeo::cli {
namespace {

// Every panel's rules in one table, named after their files, for layers, groups and colours.
Subdivision rule_table(const FacadePlan& plan, std::vector<std::uint32_t>& offsets) {
  Subdivision table;
  for (std::size_t i = 0; i < plan.subdivisions.size(); ++i) {
    offsets.push_back(static_cast<std::uint32_t>(table.rules.size()));
    for (const RuleProgram& r : plan.subdivisions[i]->rules) {
      table.rules.push_back(r);
      table.rules.back().name = plan.subdivision_names[i] + "." + r.name;
      table.rules.back().id = static_cast<std::uint32_t>(table.rules.size() - 1);
    }
  }
  return table;
}

}  // namespace

bool is_facade_file(const std::string& path) {
  return path.size() > 7 && path.compare(path.size() - 7, 7, ".facade") == 0;
}

int run_facade(const Options& o) {
  if (o.check || !o.start_mesh.empty() || o.sheet_first >= 0 || o.count || o.generations) {
    fmt::print(stderr, "anygeo-run: a facade sets each panel's generation and start itself; -g, --start, --check, "
                       "--count and --sheet are for rule files\n");
    return 2;
  }
  const Source source = Source::read_file(o.rule_file);
  Diagnostics diagnostics(&source);
  const std::optional<FacadePlan> plan = compile_facade(source, o.defines, diagnostics, read_mesh);
  std::fputs(diagnostics.format().c_str(), stderr);
  if (!plan) {
    print_error_count(diagnostics.error_count(), o.rule_file);
    return 1;
  }

  // Each panel's start faces, and where its faces go.
  struct Run {
    Subdivision subdivision;
    std::vector<Placement> placements;  // by root
  };
  std::vector<Run> runs;
  Count total = 0;
  int last = 0;
  for (const FacadePanel& p : plan->panels) {
    Run& run = runs.emplace_back(Run{*plan->subdivisions[p.subdivision], {}});
    Placement placement;
    if (p.mesh_face.empty()) {
      placement = panel_placement(p.x, p.y, p.width, p.height, p.mirror, p.rotate);
    } else {
      Face local;
      placement = face_frame(p.mesh_face, local);
      run.subdivision.start = {local};
    }
    run.placements.assign(run.subdivision.start.size(), placement);
    total += predict_counts(run.subdivision, p.generation, o.unmatched).back().faces;
    last = std::max(last, p.generation);
  }
  const Format format = format_of(o.output);
  if (format != Format::none && total > o.max_faces) {
    fmt::print(stderr, "anygeo-run: the facade has {} faces, more than --max-faces {} allows in an output file; "
                       "raise --max-faces to write it\n", to_string(total, true), o.max_faces);
    return 1;
  }

  std::vector<std::uint32_t> offsets;
  const Subdivision table = rule_table(*plan, offsets);
  Output output(o, format, table, last,
                fmt::format("{}: {} panels, {} faces", o.rule_file, plan->panels.size(), to_string(total, true)));
  std::array<std::uint64_t, kMaxFaceSize + 1> by_size{};
  const auto begin = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const FacadePanel& p = plan->panels[i];
    const Subdivision& sub = runs[i].subdivision;
    StatsSink stats(sub, p.generation, o.unmatched, false);
    std::unique_ptr<PlacingSink> placing;
    if (output.sink())
      placing = std::make_unique<PlacingSink>(*output.sink(), runs[i].placements, p.generation, last,
                                              Renumbering{offsets[p.subdivision], static_cast<std::int64_t>(i)});
    SinkPair sinks(stats, placing.get());
    Scheduler scheduler(sub, [&] { return std::make_unique<Vm>(sub); },
                        RunOptions{p.generation, o.unmatched, o.threads, o.units_per_task});
    scheduler.run(sinks);
    const auto counts = stats.results(scheduler.seconds_per_generation()).back().faces_by_size;
    for (int s = 0; s <= kMaxFaceSize; ++s) by_size[s] += counts[s];
  }
  output.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::uint64_t faces = 0;
  for (std::uint64_t n : by_size) faces += n;
  fmt::print("facade: {} panels of {} subdivisions, {} faces ({}), in {:.3f} s\n", plan->panels.size(),
             plan->subdivisions.size(), faces, faces_by_size(by_size), seconds);
  output.report();
  return 0;
}

}  // namespace anygeo::cli
