#include "cli/option_declarations.hpp"

namespace anygeo::cli {
namespace {

// What runs and what it prints.
void declare_run_options(CLI::App& app, Options& o, RawOptions& raw) {
  app.add_option("FILE", o.rule_file, "rule file (.rules) or facade (.facade)")->required();
  app.add_option("-g,--generations", o.generations, "generations to run (0 is the start shape)")
      ->check(CLI::Range(0, kMaxCountGenerations));
  app.add_option("-o,--output", o.output, "write the last generation: .obj .ply .dxf .glb .svg .png .stl .3mf");
  app.add_flag("--stats", o.stats, "per generation: faces by size, corners, allNodes, area, perimeter, jaggedness");
  app.add_option("--format", raw.format,
                 "--stats, --check and --count as a table, one JSON document or CSV (--stats only)")
      ->check(CLI::IsMember({"table", "json", "csv"}))
      ->capture_default_str();
  app.add_option("--diagnostics", raw.diagnostics, "compile errors and warnings on stderr as text or one JSON document")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  app.add_flag("--dump", o.dump, "print each rule's bytecode");
  app.add_flag("--symbols", o.symbols,
               "print every name of the file and its imports (parameters, rules, corners, nodes, lets) with where "
               "it is defined and used, as one JSON document, with the diagnostics: what an editor reads");
  app.add_option("-D,--define", raw.defines, "override a parameter: -D NAME=VALUE")->take_all();
  app.add_option("--sweep", raw.sweeps,
                 "run every value of a parameter: --sweep NAME=FROM:TO:COUNT (again for another: all combinations)")
      ->take_all();
  app.add_flag("--drop-unmatched", raw.drop,
               "drop faces whose size has no rule (the seed's behaviour); default: keep them");
  app.add_option("--max-faces", o.max_faces, "refuse to write an output of more faces than this")
      ->capture_default_str();
  app.add_flag("--count", o.count,
               "print the face counts of every generation, without running (exact; where faces choose, a bound, "
               "and the mean over seeds where they choose by chance alone)");
  app.add_option("--seed", o.seed, "what `random` draws from: the same seed gives the same output")
      ->capture_default_str();
}

// Where the run starts, what it checks, and how it shares the work out.
void declare_work_options(CLI::App& app, Options& o, RawOptions& raw) {
  app.add_option("--start", o.start_mesh, "start from the faces of a mesh (.obj with n-gons, or .ply)");
  app.add_option("--frame", raw.frame,
                 "face: subdivide each start face in its own frame, its relief along its normal (default with "
                 "--start); world: in world coordinates, the seed's z (default otherwise); X,Y,Z: in world "
                 "coordinates turned so that the relief goes along (X, Y, Z)");
  app.add_flag("--check", o.check, "verify the file's 'expect' blocks (and its imported rules'), like a test runner");
  app.add_option("--part", raw.part,
                 "run only part K of N (K/N): the K-th of N slices of the run's units of work, or of a sweep's "
                 "variants; anygeo-merge joins the parts' files");
  app.add_option("-j,--threads", o.threads, "threads (default: all cores)")->check(CLI::Range(1, 1024));
  app.add_option("--units-per-task", o.units_per_task, "units of work per parallel task (output is the same for any)")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  app.add_option("--weld", raw.weld,
                 "unit: weld vertices within each unit of work (parallel); global: across the mesh; none: every "
                 "face's corners vertices of their own (the fastest)")
      ->check(CLI::IsMember({"unit", "global", "none"}))
      ->capture_default_str();
}

// Pictures and exports.
void declare_picture_options(CLI::App& app, Options& o, RawOptions& raw) {
  app.add_option("--view", raw.view, "PNG view angles in degrees, AZIMUTH,ELEVATION (0,0 is the front elevation)")
      ->default_str("25,30");
  app.add_flag("--perspective", o.view.perspective, "PNG in perspective instead of orthographic");
  app.add_option("--color-by", o.color_by,
                 "PNG, SVG and glTF colours: size, generation, rule, area, jaggedness or material")
      ->check(CLI::IsMember({"size", "generation", "rule", "area", "jaggedness", "material"}))
      ->capture_default_str();
  app.add_option("--size", raw.size, "PNG and SVG size in pixels, WIDTHxHEIGHT")->default_str("1600x1200");
  app.add_flag("--night", o.picture.night, "PNG and SVG in the seed's night view: dark, with glowing joints");
  app.add_flag("--no-outlines", raw.no_outlines, "leave out DXF's LINE entities and the pictures' face outlines");
  app.add_flag("--no-sync", raw.no_sync, "a scratch output: do not wait for it to reach the disk");
  app.add_option("--sheet", raw.sheet, "a contact sheet of generations A to B (e.g. 1-6), written to the -o .png");
  app.add_option(
      "--html", o.html,
      "write a one-file configurator of the design (-g, -D, --seed, --view): an HTML page with its 3D view, "
      "the generation, a slider per parameter and exports, that opens offline (scripts/site builds its page)");
}

// Solids to print: STL and 3MF.
void declare_solid_options(CLI::App& app, RawOptions& raw) {
  app.add_option("--solid", raw.thickness,
                 "STL and 3MF: each face a closed shell this thick, its back behind the face along its normal "
                 "(in the file's units, after --scale)");
  app.add_option("--base", raw.base,
                 "STL and 3MF: each face a shell down to the plane z = Z (a relief plate's flat back)");
  app.add_option(
      "--frame-width", raw.frame_width,
      "STL, 3MF and --cut-sheet: each face a frame at least this wide around an opening (faces a `keep` carried stay "
      "whole)");
  app.add_option("--units", raw.units, "STL, 3MF and --cut-sheet: the unit of the file's lengths, mm, cm or m")
      ->check(CLI::IsMember({"mm", "cm", "m"}))
      ->capture_default_str();
  app.add_option("--scale", raw.scale, "STL, 3MF and --cut-sheet: every coordinate times this")->capture_default_str();
  app.add_option(
         "--min-feature", raw.min_feature,
         "STL, 3MF and --cut-sheet: warn of walls, frames and faces narrower than this many millimetres (a nozzle)")
      ->capture_default_str();
  app.add_flag("--ascii-stl", raw.ascii_stl, "STL as text rather than binary");
}

// A laser's cut sheets, an output of their own beside -o.
void declare_cut_sheet_options(CLI::App& app, Options& o, RawOptions& raw) {
  app.add_option("--cut-sheet", o.cut_sheet_path,
                 "also write the panels as a laser's cut sheets (.svg or .dxf, in mm): outlines, the openings of "
                 "--frame-width's frames and the holes dropped faces leave on a cut layer, labels on an engrave layer");
  app.add_option("--sheet-size", raw.sheet_size,
                 "--cut-sheet: one sheet's width and height in millimetres, WxH (default 600x400)");
}

}  // namespace

void declare_options(CLI::App& app, Options& options, RawOptions& raw) {
  app.description("anygeo-run: compiles a rule file and runs its subdivision for N generations, or builds a facade");
  declare_run_options(app, options, raw);
  declare_work_options(app, options, raw);
  declare_picture_options(app, options, raw);
  declare_solid_options(app, raw);
  declare_cut_sheet_options(app, options, raw);
}

}  // namespace anygeo::cli
