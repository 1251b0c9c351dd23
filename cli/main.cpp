// anygeo-run: a rule file or a facade in; statistics, counts, checks, disassembly, mesh files
// (OBJ, PLY, DXF, glTF), pictures (PNG, SVG) and contact sheets out. Everything it does goes
// through the library's API (api/anygeo.hpp); this file turns options into calls and results
// into lines for people (or, asked, into documents for programs: api/documents.hpp).
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "api/anygeo.hpp"
#include "cli/configurator.hpp"
#include "cli/facade_run.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "cli/report.hpp"
#include "cli/run_settings.hpp"
#include "cli/sweep.hpp"

namespace anygeo::cli {
namespace {

int print_counts(const Program& program, const RunSettings& base, const Options& o) {
  const auto counts = predict(program, base);
  if (o.format == OutputFormat::json) {
    std::fputs(counts_document_text(o.rule_file, counts).c_str(), stdout);
    return 0;
  }
  for (std::size_t g = 0; g < counts.size(); ++g) {
    if (counts[g].overflow) {
      fmt::print("generation {}: more than 2^128 faces; the count stops here\n", g);
      return 0;
    }
    const PredictedCounts& c = counts[g];
    const std::string count =
        fmt::format("{} face{} ({}{}), {} corners", to_string(c.faces, true), c.faces == 1 ? "" : "s",
                    c.exact ? "" : "by size at most ", faces_by_size(c.by_size, true), to_string(c.corners, true));
    if (c.exact) {
      fmt::print("generation {}: {}\n", g, count);
    } else if (c.expected) {
      fmt::print("generation {}: depends on chance; about {} face{} ({}), {} corners; at most {}\n", g,
                 about(c.expected->faces), std::round(c.expected->faces) == 1 ? "" : "s",
                 expected_by_size(c.expected->by_size), about(c.expected->corners), count);
    } else {
      // A bound's sizes are each the most of that size alone, and may add up to more than the faces.
      fmt::print("generation {}: depends on the geometry; at most {}\n", g, count);
    }
  }
  return 0;
}

int contact_sheet(const Program& program, const Options& o, RunSettings settings) {
  if (format_of(o.output) != Format::png) {
    fmt::print(stderr, "anygeo-run: --sheet draws a PNG: give -o SHEET.png\n");
    return 2;
  }
  settings.max_faces = o.max_faces;
  WriterSettings sheet;
  sheet.picture.title = fmt::format("{}: generations {} to {}", o.rule_file, o.sheet_first, o.sheet_last);
  const WriterSettings writer = writer_settings(o, std::move(sheet));
  // The library checks every generation's size before it opens the file.
  if (!within_face_limit(o, "draw them", [&] {
        write_contact_sheet(program, settings, o.sheet_first, o.sheet_last, o.output, writer);
      }))
    return 1;
  fmt::print("wrote {}: generations {} to {}\n", o.output, o.sheet_first, o.sheet_last);
  return 0;
}

int check(const Program& program, const Options& o) {
  std::optional<CheckReport> report;
  const bool json = o.format == OutputFormat::json;
  if (!json) {
    fmt::print("{}\n", program.name());
    std::fflush(stdout);
  }
  if (!within_face_limit(o, "check it", [&] { report = check_expectations(program, o.max_faces, o.threads, o.seed); }))
    return 1;
  std::fputs((json ? document_text(check_document(program.name(), *report)) : report->text(program.name())).c_str(),
             stdout);
  return report->results.empty() || report->failed() ? 1 : 0;
}

// The size check: nothing is opened or run for a generation that cannot be counted or written.
// Says how big a run will be when it is big or goes to a file.
bool size_check(const Plan& plan, const Options& o, Format format) {
  const PredictedCounts& predicted = plan.counts();
  if (predicted.overflow || predicted.faces > (Count(1) << 63)) {
    fmt::print(stderr, "anygeo-run: generation {} has more than 2^63 faces; no run can count them\n", o.generations);
    return false;
  }
  const FileSize file = plan.file_size(format);
  std::string about = file.bytes > 0 ? fmt::format(" (about {})", gigabytes(file.bytes)) : std::string();
  if (file.bytes > 0 && file.expected_bytes)
    about = fmt::format(" (about {} at most, {} by the mean)", gigabytes(file.bytes), gigabytes(*file.expected_bytes));
  if (format != Format::none && !within_face_limit(o, "write it", plan, about)) return false;
  if (predicted.faces < 10'000'000 && format == Format::none) return true;
  // Where chance decides, the mean says more of the run to come than the bound.
  const bool by_chance = !predicted.exact && predicted.expected;
  std::string faces = fmt::format("{}{} faces", predicted.exact ? "" : "at most ", to_string(predicted.faces, true));
  double corners = static_cast<double>(predicted.corners);
  if (by_chance) {
    faces = fmt::format("about {} faces (at most {})", anygeo::about(predicted.expected->faces),
                        to_string(predicted.faces, true));
    corners = predicted.expected->corners;
  }
  const char* estimate = by_chance ? "about " : "";
  fmt::print(stderr, "generation {}: {}, {}{} of positions{}\n", o.generations, faces, estimate,
             gigabytes(corners * 12),
             file.bytes > 0
                 ? fmt::format(", about {} of {}", gigabytes(corners * bytes_per_corner(format)), format_name(format))
                 : std::string());
  return true;
}

// The table (or CSV) and the closing lines, or one JSON document of both. With CSV on stdout the
// closing lines go to stderr.
void summary(const Program& program, const Options& o, const RunReport& report, const Writer* writer,
             const std::optional<PartManifest>& part) {
  const RunSummary run{o.generations,
                       report.seconds,
                       peak_memory_mb(),
                       writer ? std::optional(o.output) : std::nullopt,
                       writer ? std::optional(writer->summary()) : std::nullopt,
                       part ? std::optional(manifest_json(*part)) : std::nullopt};
  const std::string stats = !o.stats ? std::string()
                            : o.format == OutputFormat::json
                                ? document_text(stats_document(o.rule_file, report.generations, run))
                            : o.format == OutputFormat::csv ? stats_csv(report.generations)
                                                            : format_stats(report.generations);
  std::fputs(stats.c_str(), stdout);
  std::fputs(non_finite_warnings(report.generations, program.rule_names()).c_str(), stderr);
  if (o.format == OutputFormat::json) return;
  std::FILE* lines = o.format == OutputFormat::csv ? stderr : stdout;
  const GenerationStats& last = report.generations.back();
  fmt::print(lines, "generation {}: {} face{} ({}), {} corners, {} nodes, in {:.3f} s, peak memory {} MB\n",
             o.generations, last.faces, last.faces == 1 ? "" : "s", faces_by_size(last.faces_by_size), last.corners,
             last.all_nodes, report.seconds, run.peak_memory_mb);
  if (run.wrote) fmt::print(lines, "{}\n", *run.wrote);
  if (part)
    fmt::print(lines, "part {}/{}: units {} to {} of {}{}\n", part->index, part->count, part->first_unit,
               part->end_unit, part->units, writer ? ", manifest " + o.output + ".part" : std::string());
}

// With --part: the part's file is one that merges (no picture), or there is none and --stats says
// what the part is for.
bool part_output_problem(const Options& o, Format format) {
  if (format == Format::obj || format == Format::ply || format == Format::dxf || format == Format::stl ||
      (format == Format::none && o.stats))
    return false;
  fmt::print(stderr, "anygeo-run: --part {}/{} writes a part's .obj, .ply, .dxf or .stl (-o) or its --stats; {}\n",
             o.part->index, o.part->count,
             format == Format::none ? "give one" : "parts of pictures, glTF scenes and 3MF packages do not merge");
  return true;
}

std::string run_description(const Options& o) {
  std::string text = fmt::format("{}, generation {}", o.rule_file, o.generations);
  for (const ParamOverride& d : o.defines) text += fmt::format(", -D {}={}", d.name, d.value);
  if (o.unmatched == Unmatched::drop) text += ", --drop-unmatched";
  if (!o.start_mesh.empty()) text += ", --start " + o.start_mesh;
  return text;
}

// --symbols: the analysis, whole even where the file has errors (then the exit code is 1).
int print_symbols(const Options& o) {
  if (is_facade_file(o.rule_file)) {
    fmt::print(stderr, "anygeo-run: --symbols analyses rule files; facades are not analysed yet\n");
    return 2;
  }
  const Analysis analysis = analyze(o.rule_file, read_rule_text(o.rule_file), o.defines);
  std::fputs(document_text(symbols_document(o.rule_file, analysis)).c_str(), stdout);
  return analysis.compiled.errors ? 1 : 0;
}

int run_rule_file(const Options& o) {
  const Compilation<Program> compiled = compile_file(o.rule_file, o.defines);
  if (!reported(compiled, o.rule_file, o.diagnostics_json)) return 1;
  const Program& program = *compiled.value;
  if (o.dump) std::fputs(disassemble(program).c_str(), stdout);
  if (o.check) return check(program, o);
  RunSettings settings = run_settings(o);  // with a --start mesh's faces, so moved on, never copied
  if (o.count) return print_counts(program, settings, o);
  if (o.sheet_first >= 0) return contact_sheet(program, o, std::move(settings));

  const Format format = format_of(o.output);
  if (o.part) {
    if (part_output_problem(o, format)) return 2;
    settings.part = *o.part;
  }
  if (o.generations > kMaxRunGenerations) {
    fmt::print(stderr, "anygeo-run: a run goes to generation {} at most; --count gives the counts of any generation\n",
               kMaxRunGenerations);
    return 1;
  }
  // The limit is of an output file: statistics alone may count any run.
  if (format != Format::none || o.cut_sheet) settings.max_faces = o.max_faces;
  settings.measure = o.stats;
  std::optional<Progress> progress;  // drawn from the plan's counts
  settings.progress = [&](std::uint64_t done, std::uint64_t total) { progress->update(done, total); };
  Plan plan = anygeo::plan(program, std::move(settings));
  if (!size_check(plan, o, format)) return 1;
  progress.emplace(plan.counts().faces, plan.counts().exact, stderr_is_terminal());
  std::unique_ptr<Writer> writer;
  if (format != Format::none) {
    writer = std::make_unique<Writer>(o.output, plan, writer_settings(o, output_settings(plan)));
  }
  std::unique_ptr<Writer> sheet;
  if (o.cut_sheet)
    sheet = std::make_unique<Writer>(o.cut_sheet_path, plan, cut_sheet_settings(o, output_settings(plan)));
  const RunReport report = execute(plan, {writer ? &writer->sink() : nullptr, sheet ? &sheet->sink() : nullptr});
  progress->finish();
  commit_all({writer.get(), sheet.get()}, o);
  std::optional<PartManifest> part;
  if (o.part) {
    part = part_manifest(plan, report, writer.get(), o.rule_file, run_description(o));
    if (writer) write_manifest(o.output, *part);
  }
  summary(program, o, report, writer.get(), part);
  if (sheet) fmt::print(o.format == OutputFormat::table ? stdout : stderr, "{}\n", sheet->summary());
  for (const Writer* w : {writer.get(), sheet.get()})
    if (w) print_warnings(writer_warnings(*w, o));
  return 0;
}

}  // namespace
}  // namespace anygeo::cli

int main(int argc, char** argv) {
  anygeo::remove_temporaries_on_signals();
  int exit_code = 0;
  const auto options = anygeo::cli::parse_options(argc, argv, exit_code);
  if (!options) return exit_code;
  try {
    if (!options->sweeps.empty()) return anygeo::cli::run_sweep(*options);
    if (!options->html.empty()) return anygeo::cli::write_configurator(*options);
    if (options->symbols) return anygeo::cli::print_symbols(*options);
    if (options->part && anygeo::is_facade_file(options->rule_file)) {
      fmt::print(stderr, "anygeo-run: --part splits a rule file's run, not a facade's\n");
      return 2;
    }
    return anygeo::is_facade_file(options->rule_file) ? anygeo::cli::run_facade(*options)
                                                      : anygeo::cli::run_rule_file(*options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "\nanygeo-run: {}\n", e.what());
    return 1;
  }
}
