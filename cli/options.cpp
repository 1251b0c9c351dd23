#include "cli/options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace anygeo::cli {

static std::string parse_define(const std::string& text, std::vector<ParamOverride>& defines) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return "expected NAME=VALUE, got '" + text + "'";
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  char* end = nullptr;
  errno = 0;
  const float v = std::strtof(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    return "the value of " + name + " must be a finite float32 number, got '" + value + "'";
  defines.push_back({name, v});
  return "";
}

static std::string parse_sweep(const std::string& text, std::vector<Sweep>& sweeps) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return "expected NAME=FROM:TO:COUNT, e.g. w1=0.3:0.7:5";
  Sweep sweep{text.substr(0, eq)};
  const std::string range = text.substr(eq + 1);
  int used = 0;
  if (std::sscanf(range.c_str(), "%lf:%lf:%d%n", &sweep.from, &sweep.to, &sweep.count, &used) != 3 ||
      used != static_cast<int>(range.size()))
    return "expected NAME=FROM:TO:COUNT, e.g. w1=0.3:0.7:5";
  const double largest = std::numeric_limits<float>::max();
  if (!(std::fabs(sweep.from) <= largest && std::fabs(sweep.to) <= largest))
    return "FROM and TO must be finite float32 numbers";
  if (sweep.count < 1) return "COUNT must be 1 or more";
  for (const Sweep& other : sweeps)
    if (other.name == sweep.name) return sweep.name + " is swept twice";
  sweeps.push_back(sweep);
  return "";
}

std::optional<Options> parse_options(int argc, char** argv, int& exit_code) {
  Options o;
  CLI::App app{"anygeo-run: compiles a rule file and runs its subdivision for N generations, or builds a facade"};
  app.add_option("FILE", o.rule_file, "rule file (.rules) or facade (.facade)")->required();
  app.add_option("-g,--generations", o.generations, "generations to run (0 is the start shape)")
      ->check(CLI::Range(0, kMaxCountGenerations));
  app.add_option("-o,--output", o.output, "write the last generation: .obj .ply .dxf .glb .svg .png");
  app.add_flag("--stats", o.stats, "per generation: faces by size, corners, allNodes, area, perimeter, jaggedness");
  std::string format = "table", diagnostics = "text";
  app.add_option("--format", format, "--stats, --check and --count as a table, one JSON document or CSV (--stats only)")
      ->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();
  app.add_option("--diagnostics", diagnostics, "compile errors and warnings on stderr as text or one JSON document")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  app.add_flag("--dump", o.dump, "print each rule's bytecode");
  std::vector<std::string> defines;
  app.add_option("-D,--define", defines, "override a parameter: -D NAME=VALUE")->take_all();
  std::vector<std::string> sweeps;
  app.add_option("--sweep", sweeps,
                 "run every value of a parameter: --sweep NAME=FROM:TO:COUNT (again for another: all combinations)")
      ->take_all();
  bool drop = false;
  app.add_flag("--drop-unmatched", drop, "drop faces whose size has no rule (the seed's behaviour); default: keep them");
  app.add_option("--max-faces", o.max_faces, "refuse to write an output of more faces than this")
      ->capture_default_str();
  app.add_flag("--count", o.count,
               "print the face counts of every generation, without running (exact; where faces choose, a bound, "
               "and the mean over seeds where they choose by chance alone)");
  app.add_option("--seed", o.seed, "what `random` draws from: the same seed gives the same output")
      ->capture_default_str();
  app.add_option("--start", o.start_mesh, "start from the faces of a mesh (.obj with n-gons, or .ply)");
  std::string frame;
  app.add_option("--frame", frame,
                 "face: subdivide each start face in its own frame, its relief along its normal (default with "
                 "--start); world: in world coordinates, the seed's z (default otherwise); X,Y,Z: in world "
                 "coordinates turned so that the relief goes along (X, Y, Z)");
  app.add_flag("--check", o.check, "verify the file's 'expect' blocks (and its imported rules'), like a test runner");
  std::string part;
  app.add_option("--part", part,
                 "run only part K of N (K/N): the K-th of N slices of the run's units of work, or of a sweep's "
                 "variants; anygeo-merge joins the parts' files");
  app.add_option("-j,--threads", o.threads, "threads (default: all cores)")->check(CLI::Range(1, 1024));
  app.add_option("--units-per-task", o.units_per_task, "units of work per parallel task (output is the same for any)")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  std::string weld = "unit";
  app.add_option("--weld", weld,
                 "unit: weld vertices within each unit of work (parallel); global: across the mesh; none: every "
                 "face's corners vertices of their own (the fastest)")
      ->check(CLI::IsMember({"unit", "global", "none"}))
      ->capture_default_str();
  std::string view, size, sheet;
  app.add_option("--view", view, "PNG view angles in degrees, AZIMUTH,ELEVATION (0,0 is the front elevation)")
      ->default_str("25,30");
  app.add_flag("--perspective", o.view.perspective, "PNG in perspective instead of orthographic");
  app.add_option("--color-by", o.color_by, "PNG, SVG and glTF colours: size, generation, rule, area, jaggedness or material")
      ->check(CLI::IsMember({"size", "generation", "rule", "area", "jaggedness", "material"}))
      ->capture_default_str();
  app.add_option("--size", size, "PNG and SVG size in pixels, WIDTHxHEIGHT")->default_str("1600x1200");
  app.add_flag("--night", o.picture.night, "PNG and SVG in the seed's night view: dark, with glowing joints");
  bool no_outlines = false;
  app.add_flag("--no-outlines", no_outlines, "leave out DXF's LINE entities and the pictures' face outlines");
  app.add_option("--sheet", sheet, "a contact sheet of generations A to B (e.g. 1-6), written to the -o .png");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return std::nullopt;
  }
  for (const std::string& d : defines) {
    if (std::string error = parse_define(d, o.defines); !error.empty()) {
      fmt::print(stderr, "anygeo-run: -D {}: {}\n", d, error);
      exit_code = 2;
      return std::nullopt;
    }
  }
  auto fail = [&](const std::string& message) {
    fmt::print(stderr, "anygeo-run: {}\n", message);
    exit_code = 2;
    return std::nullopt;
  };
  for (const std::string& text : sweeps) {
    if (std::string error = parse_sweep(text, o.sweeps); !error.empty()) return fail("--sweep " + text + ": " + error);
    for (const ParamOverride& d : o.defines)
      if (d.name == o.sweeps.back().name) return fail(d.name + " is both swept and set with -D: give one");
  }
  double variants = 1;
  for (const Sweep& s : o.sweeps) variants *= s.count;
  if (variants > kMaxSweepVariants)
    return fail(fmt::format("--sweep: {:.0f} variants; a sweep runs {} at most", variants, kMaxSweepVariants));
  if (!o.sweeps.empty() && (o.count || o.check || o.dump || !sheet.empty() || format == "csv"))
    return fail("--sweep runs the variants: not with --count, --check, --dump, --sheet or --format csv");
  if (!view.empty() && std::sscanf(view.c_str(), "%f,%f", &o.view.azimuth, &o.view.elevation) != 2)
    return fail("--view " + view + ": expected AZIMUTH,ELEVATION in degrees, e.g. 25,30");
  if (!size.empty() && std::sscanf(size.c_str(), "%dx%d", &o.picture.width, &o.picture.height) != 2)
    return fail("--size " + size + ": expected WIDTHxHEIGHT in pixels, e.g. 1600x1200");
  if (!sheet.empty()) {
    if (std::sscanf(sheet.c_str(), "%d-%d", &o.sheet_first, &o.sheet_last) != 2 || o.sheet_first < 0 ||
        o.sheet_last < o.sheet_first || o.sheet_last > kMaxRunGenerations || o.sheet_last - o.sheet_first > 11)
      return fail("--sheet " + sheet + ": expected A-B, generations 0 to 24, at most 12 of them, e.g. 1-6");
  }
  if (!frame.empty() && frame != "face" && frame != "world") {
    std::array<double, 3> d{};
    char end = 0;
    if (std::sscanf(frame.c_str(), "%lf,%lf,%lf%c", &d[0], &d[1], &d[2], &end) != 3 ||
        !(std::hypot(d[0], d[1], d[2]) > 0) || !std::isfinite(d[0] + d[1] + d[2]))
      return fail("--frame " + frame + ": expected face, world, or a direction X,Y,Z such as 0,-1,0");
    o.relief = d;
  }
  if (!part.empty()) {
    try {
      o.part = parse_part(part);
    } catch (const std::invalid_argument& e) {
      return fail("--part " + part + ": " + e.what());
    }
    if (o.count || o.check || !sheet.empty())
      return fail("--part splits a run: not with --count, --check or --sheet");
    if (weld == "global") return fail("--part welds per unit of work: --weld global needs the whole mesh at once");
  }
  if (format != "table" && !o.stats && !o.check && !o.count)
    return fail("--format " + format + " is for --stats, --check and --count");
  if (format == "csv" && (o.check || o.count)) return fail("--format csv is for --stats: the others are a table or json");
  if (format != "table" && (o.dump || !sheet.empty() || (o.count && (o.stats || o.check))))
    return fail("--format " + format + " prints one document: not with --dump or --sheet, nor --count with --stats or --check");
  o.format = format == "json" ? OutputFormat::json : format == "csv" ? OutputFormat::csv : OutputFormat::table;
  o.diagnostics_json = diagnostics == "json";
  o.face_frames = frame.empty() ? !o.start_mesh.empty() : frame == "face";
  o.outlines = o.picture.outlines = !no_outlines;
  o.unmatched = drop ? Unmatched::drop : Unmatched::keep;
  o.weld = *weld_named(weld);
  return o;
}

}  // namespace anygeo::cli
