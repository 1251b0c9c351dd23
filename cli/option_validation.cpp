#include "cli/option_validation.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace anygeo::cli {
namespace {

using Refusal = std::optional<std::string>;

std::string parse_define(const std::string& text, std::vector<ParamOverride>& defines) {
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

std::string parse_sweep(const std::string& text, std::vector<Sweep>& sweeps) {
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

// -D and --sweep, and what a sweep runs with.
Refusal check_parameters(const RawOptions& raw, Options& o) {
  for (const std::string& d : raw.defines)
    if (std::string error = parse_define(d, o.defines); !error.empty()) return "-D " + d + ": " + error;
  for (const std::string& text : raw.sweeps) {
    if (std::string error = parse_sweep(text, o.sweeps); !error.empty()) return "--sweep " + text + ": " + error;
    for (const ParamOverride& d : o.defines)
      if (d.name == o.sweeps.back().name) return d.name + " is both swept and set with -D: give one";
  }
  double variants = 1;
  for (const Sweep& s : o.sweeps) variants *= s.count;
  if (variants > kMaxSweepVariants)
    return fmt::format("--sweep: {:.0f} variants; a sweep runs {} at most", variants, kMaxSweepVariants);
  if (!o.sweeps.empty() && (o.count || o.check || o.dump || !raw.sheet.empty() || raw.format == "csv"))
    return "--sweep runs the variants: not with --count, --check, --dump, --sheet or --format csv";
  return std::nullopt;
}

Refusal check_pictures(const RawOptions& raw, Options& o) {
  if (!raw.view.empty() && std::sscanf(raw.view.c_str(), "%f,%f", &o.view.azimuth, &o.view.elevation) != 2)
    return "--view " + raw.view + ": expected AZIMUTH,ELEVATION in degrees, e.g. 25,30";
  if (!raw.size.empty() && std::sscanf(raw.size.c_str(), "%dx%d", &o.picture.width, &o.picture.height) != 2)
    return "--size " + raw.size + ": expected WIDTHxHEIGHT in pixels, e.g. 1600x1200";
  if (!raw.sheet.empty()) {
    if (std::sscanf(raw.sheet.c_str(), "%d-%d", &o.sheet_first, &o.sheet_last) != 2 || o.sheet_first < 0 ||
        o.sheet_last < o.sheet_first || o.sheet_last > kMaxRunGenerations || o.sheet_last - o.sheet_first > 11)
      return "--sheet " + raw.sheet + ": expected A-B, generations 0 to 24, at most 12 of them, e.g. 1-6";
  }
  return std::nullopt;
}

Refusal check_frame(const RawOptions& raw, Options& o) {
  if (!raw.frame.empty() && raw.frame != "face" && raw.frame != "world") {
    std::array<double, 3> d{};
    char end = 0;
    if (std::sscanf(raw.frame.c_str(), "%lf,%lf,%lf%c", &d[0], &d[1], &d[2], &end) != 3 ||
        !(std::hypot(d[0], d[1], d[2]) > 0) || !std::isfinite(d[0] + d[1] + d[2]))
      return "--frame " + raw.frame + ": expected face, world, or a direction X,Y,Z such as 0,-1,0";
    o.relief = d;
  }
  return std::nullopt;
}

Refusal check_part(const RawOptions& raw, Options& o) {
  if (raw.part.empty()) return std::nullopt;
  try {
    o.part = parse_part(raw.part);
  } catch (const std::invalid_argument& e) {
    return "--part " + raw.part + ": " + e.what();
  }
  if (o.count || o.check || !raw.sheet.empty()) return "--part splits a run: not with --count, --check or --sheet";
  if (raw.weld == "global") return "--part welds per unit of work: --weld global needs the whole mesh at once";
  return std::nullopt;
}

// --html writes the design for a browser to run: nothing else is run or written.
Refusal check_html(const RawOptions& raw, Options& o) {
  if (o.html.empty()) return std::nullopt;
  if (!o.html.ends_with(".html") && !o.html.ends_with(".htm"))
    return "--html " + o.html + ": a page's name ends in .html";
  if (!o.output.empty() || o.stats || o.count || o.check || o.dump || !o.start_mesh.empty() || !raw.sheet.empty() ||
      !raw.part.empty() || !raw.sweeps.empty())
    return "--html writes the design's configurator: not with -o, --stats, --count, --check, --dump, --start, "
           "--sheet, --part or --sweep";
  if (o.generations > kMaxRunGenerations)
    return fmt::format("--html: a configurator runs to generation {} at most", kMaxRunGenerations);
  if (!(std::fabs(o.view.elevation) <= 90))
    return "--view " + raw.view + ": a configurator looks from an elevation of -90 to 90 degrees";
  return std::nullopt;
}

// --solid T or --base Z make solids, which only STL and 3MF hold; the others shape them.
Refusal check_solid(const RawOptions& raw, Options& o) {
  const bool solid_output = o.output.ends_with(".stl") || o.output.ends_with(".3mf");
  const bool shaped = raw.frame_width || raw.units != "mm" || raw.scale != 1 || raw.min_feature != 0.4 || raw.ascii_stl;
  if (!raw.thickness && !raw.base) {
    if (solid_output)
      return o.output + ": STL and 3MF hold solids: give a thickness (--solid T) or a base plane (--base Z)";
    if (raw.ascii_stl) return "--ascii-stl is for an .stl (-o)";
    if (shaped && o.cut_sheet_path.empty())
      return "--frame-width, --units, --scale and --min-feature shape solids and cut sheets: give --solid T, "
             "--base Z or --cut-sheet FILE";
    return std::nullopt;
  }
  if (!solid_output) return "--solid and --base make solids, which an .stl or a .3mf (-o) holds";
  if (raw.thickness && raw.base)
    return "--solid T puts each shell's back behind its face, --base Z on a plane: give one";
  if (raw.ascii_stl && !o.output.ends_with(".stl")) return "--ascii-stl is for an .stl";
  SolidSettings solid;
  solid.thickness = raw.thickness.value_or(0);
  solid.base = raw.base;
  solid.frame = raw.frame_width;
  solid.units = *units_named(raw.units);
  solid.scale = raw.scale;
  solid.min_feature_mm = raw.min_feature;
  solid.ascii_stl = raw.ascii_stl;
  if (const std::string problem = solid_settings_problem(solid); !problem.empty()) return problem;
  o.solid = solid;
  return std::nullopt;
}

// --cut-sheet FILE: a laser's sheets beside -o, shaped by the solids' frame, scale and units.
Refusal check_cut_sheet(const RawOptions& raw, Options& o) {
  if (o.cut_sheet_path.empty()) {
    if (raw.sheet_size) return "--sheet-size is the size of --cut-sheet's sheets: give --cut-sheet FILE";
    return std::nullopt;
  }
  const std::string& path = o.cut_sheet_path;
  if (!path.ends_with(".svg") && !path.ends_with(".dxf"))
    return "--cut-sheet " + path + ": a cut sheet is an .svg or a .dxf";
  if (path == o.output) return "--cut-sheet " + path + ": is -o's file too: give each its own";
  if (o.part || !raw.sweeps.empty() || !raw.sheet.empty() || o.count || o.check || !o.html.empty())
    return "--cut-sheet writes one run's panels: not with --part, --sweep, --sheet, --count, --check or --html";
  CutSheetSettings sheet;
  const std::string text = raw.sheet_size.value_or("600x400");
  // A length that is the whole of its text: "600", "297.5"; not "", " 600" or "600mm".
  const auto length = [](const std::string& part) -> std::optional<double> {
    if (part.empty() || std::isspace(static_cast<unsigned char>(part[0]))) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(part.c_str(), &end);
    if (end != part.c_str() + part.size()) return std::nullopt;
    return value;
  };
  const std::size_t by = text.find('x');
  const std::optional<double> width = length(text.substr(0, by));
  const std::optional<double> height = by == std::string::npos ? std::nullopt : length(text.substr(by + 1));
  if (!width || !height) return "--sheet-size " + text + ": give the width and height in mm, WxH";
  sheet.width_mm = *width;
  sheet.height_mm = *height;
  sheet.frame = raw.frame_width;
  sheet.units = *units_named(raw.units);
  sheet.scale = raw.scale;
  sheet.min_feature_mm = raw.min_feature;
  if (const std::string problem = cut_sheet_settings_problem(sheet); !problem.empty())
    return "--cut-sheet " + path + ": " + problem;
  o.cut_sheet = sheet;
  return std::nullopt;
}

Refusal check_format(const RawOptions& raw, const Options& o) {
  const std::string& format = raw.format;
  if (format != "table" && !o.stats && !o.check && !o.count)
    return "--format " + format + " is for --stats, --check and --count";
  if (format == "csv" && (o.check || o.count)) return "--format csv is for --stats: the others are a table or json";
  if (format != "table" && (o.dump || !raw.sheet.empty() || (o.count && (o.stats || o.check))))
    return "--format " + format +
           " prints one document: not with --dump or --sheet, nor --count with --stats or --check";
  return std::nullopt;
}

// The choices the declarations kept as words or flags, as Options holds them.
void read_choices(const RawOptions& raw, Options& o) {
  o.format = raw.format == "json" ? OutputFormat::json : raw.format == "csv" ? OutputFormat::csv : OutputFormat::table;
  o.diagnostics_json = raw.diagnostics == "json";
  o.face_frames = raw.frame.empty() ? !o.start_mesh.empty() : raw.frame == "face";
  o.outlines = o.picture.outlines = !raw.no_outlines;
  o.synced = !raw.no_sync;
  o.unmatched = raw.drop ? Unmatched::drop : Unmatched::keep;
  o.weld = *weld_named(raw.weld);
}

}  // namespace

std::optional<std::string> validate_options(const RawOptions& raw, Options& options) {
  for (const auto check :
       {check_parameters, check_pictures, check_frame, check_part, check_html, check_solid, check_cut_sheet})
    if (Refusal refusal = check(raw, options)) return refusal;
  if (Refusal refusal = check_format(raw, options)) return refusal;
  read_choices(raw, options);
  return std::nullopt;
}

}  // namespace anygeo::cli
