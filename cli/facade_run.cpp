#include "cli/facade_run.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "api/anygeo.hpp"
#include "cli/report.hpp"
#include "cli/run_settings.hpp"

namespace anygeo::cli {

int run_facade(const Options& o) {
  if (o.check || !o.start_mesh.empty() || o.sheet_first >= 0 || o.count || o.generations ||
      o.format != OutputFormat::table) {
    fmt::print(stderr,
               "anygeo-run: a facade sets each panel's generation and start itself; -g, --start, --check, "
               "--count, --sheet and --format are for rule files\n");
    return 2;
  }
  const Compilation<Facade> compiled = compile_facade_file(o.rule_file, o.defines);
  if (!reported(compiled, o.rule_file, o.diagnostics_json)) return 1;
  const Facade& facade = *compiled.value;
  const Format format = format_of(o.output);
  RunSettings settings = run_settings(o);
  if (format != Format::none || o.cut_sheet) settings.max_faces = o.max_faces;
  Plan plan = anygeo::plan(facade, std::move(settings));
  if (!within_face_limit(o, "write it", plan)) return 1;
  std::unique_ptr<Writer> writer;
  if (format != Format::none)
    writer = std::make_unique<Writer>(o.output, plan, writer_settings(o, output_settings(plan)));
  std::unique_ptr<Writer> sheet;
  if (o.cut_sheet)
    sheet = std::make_unique<Writer>(o.cut_sheet_path, plan, cut_sheet_settings(o, output_settings(plan)));
  const RunReport report = execute(plan, {writer ? &writer->sink() : nullptr, sheet ? &sheet->sink() : nullptr});
  commit_all({writer.get(), sheet.get()}, o);
  fmt::print("facade: {} panels of {} subdivisions, {} faces ({}), in {:.3f} s\n", facade.panel_count(),
             facade.subdivision_count(), report.faces, faces_by_size(report.faces_by_size), report.seconds);
  for (const Writer* w : {writer.get(), sheet.get()})
    if (w) fmt::print("{}\n", w->summary());
  for (const Writer* w : {writer.get(), sheet.get()})
    if (w) print_warnings(writer_warnings(*w, o));
  return 0;
}

}  // namespace anygeo::cli
