// anygeo-merge: the parts of a run split with `anygeo-run --part K/N` (on many machines, say) joined
// into the file the whole run writes, byte for byte, and the whole run's statistics. Everything it
// does is the library's merge_parts (api/anygeo.hpp); this file turns arguments into the call and
// the result into what anygeo-run would have printed.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdio>

#include "api/anygeo.hpp"
#include "cli/report.hpp"

namespace anygeo::cli {
namespace {

std::string wrote(const std::string& out, const PartManifest& whole) {
  if (whole.solid) return solid_summary(out, whole.solid_report, *whole.solid);
  if (whole.format == "dxf")
    return fmt::format("wrote {}: {} 3DFACE and {} LINE entities", out, whole.faces, whole.lines);
  return fmt::format("wrote {}: {} faces, {} vertices", out, whole.faces, whole.vertices);
}

int merge(const std::string& out, const std::vector<std::string>& parts, bool stats, const std::string& format) {
  const bool document = out.size() > 5 && out.ends_with(".json");
  const PartManifest whole = merge_parts(document ? std::string() : out, parts);
  const std::optional<std::string> line = document ? std::nullopt : std::optional(wrote(out, whole));
  // After the line that says what was written, as the run prints them: what it would have warned
  // of its shells.
  const auto warn = [&] {
    if (whole.solid)
      for (const std::string& warning : solid_warnings(whole.solid_report, *whole.solid))
        fmt::print(stderr, "anygeo-merge: warning: {}\n", warning);
  };
  if ((document || stats) && !whole.measured) {
    fmt::print(stderr,
               "anygeo-merge: the parts ran without --stats, so their areas, perimeters and jaggedness "
               "were not gathered: run them with --stats\n");
    return 1;
  }
  const RunSummary summary{
      whole.generation, whole.seconds, peak_memory_mb(), document ? std::nullopt : std::optional(out), line,
      std::nullopt};
  if (document) {
    write_file(out, document_text(stats_document(whole.file, whole.stats, summary)));
    fmt::print("wrote {}: the statistics of {}, from {} parts\n", out, whole.run, parts.size());
    return 0;
  }
  if (!stats) {
    fmt::print("{}\n", *line);
    warn();
    return 0;
  }
  if (format == "json") {
    std::fputs(document_text(stats_document(whole.file, whole.stats, summary)).c_str(), stdout);
    return 0;
  }
  std::fputs((format == "csv" ? stats_csv(whole.stats) : format_stats(whole.stats)).c_str(), stdout);
  fmt::print(format == "csv" ? stderr : stdout, "{}\n", *line);
  warn();
  return 0;
}

}  // namespace
}  // namespace anygeo::cli

int main(int argc, char** argv) {
  anygeo::remove_temporaries_on_signals();
  std::string out, format = "table";
  std::vector<std::string> parts;
  bool stats = false;
  CLI::App app{
      "anygeo-merge: joins the parts of a run split with anygeo-run --part K/N into the file the whole run "
      "writes, byte for byte (OBJ, PLY, DXF, STL), and its statistics"};
  app.add_option("OUT", out,
                 "the whole run's file (.obj .ply .dxf .stl), or its --stats --format json document (.json)")
      ->required();
  app.add_option("PART", parts,
                 "every part, in any order: its file (with its manifest, FILE.part, beside it) or, for a .json OUT, "
                 "its --stats --format json document")
      ->required();
  app.add_flag("--stats", stats, "print the whole run's statistics, as anygeo-run --stats prints them");
  app.add_option("--format", format, "--stats as a table, one JSON document or CSV")
      ->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (format != "table" && !stats) {
    fmt::print(stderr, "anygeo-merge: --format {} is for --stats\n", format);
    return 2;
  }
  try {
    return anygeo::cli::merge(out, parts, stats, format);
  } catch (const std::exception& e) {
    fmt::print(stderr, "anygeo-merge: {}\n", e.what());
    return 1;
  }
}
