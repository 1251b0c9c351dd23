// The command line of anygeo-run.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo::cli {

// Faces an output file may hold unless --max-faces says otherwise: generation 9 of Subdivision 43
// (6.3 million faces, about 0.5 GB of OBJ) passes, generation 10 (3 GB) must be asked for.
inline constexpr std::uint64_t kDefaultMaxOutputFaces = 10'000'000;

// --count computes in 128 bits and says when even that overflows; this only bounds its table.
inline constexpr int kMaxCountGenerations = 1000;

// `--format`: how --stats and --check print; json and csv leave stdout to one document.
enum class OutputFormat { table, json, csv };

// Each variant of a sweep is compiled and held before any is run: this bounds them (and their time).
inline constexpr int kMaxSweepVariants = 1000;

// `--sweep NAME=FROM:TO:COUNT`: COUNT values of a parameter, evenly spaced, both ends included.
struct Sweep {
  std::string name;
  double from = 0, to = 0;
  int count = 1;
};

struct Options {
  std::string rule_file;
  int generations = 0;
  std::string output;
  bool stats = false;
  OutputFormat format = OutputFormat::table;
  bool diagnostics_json = false;  // --diagnostics json: the compile diagnostics as a document on stderr
  bool dump = false;
  std::vector<ParamOverride> defines;
  std::vector<Sweep> sweeps;  // each flag's values against every other's, the first varying slowest
  Unmatched unmatched = Unmatched::keep;
  std::uint64_t max_faces = kDefaultMaxOutputFaces;
  bool count = false;
  bool check = false;
  std::string start_mesh;                       // --start: an OBJ or PLY whose faces are generation 0
  bool face_frames = false;                     // --frame face: each start face subdivided in its own frame
  std::optional<std::array<double, 3>> relief;  // --frame X,Y,Z: one frame for all, its z along this
  std::optional<RunPart> part;                  // --part K/N: a slice of the run's units (or of a sweep's variants)
  int threads = 0;                              // all cores
  int units_per_task = 1;
  std::uint64_t seed = 0;
  Weld weld = Weld::unit;
  // Pictures and exports.
  std::string color_by = "size";
  View view{25, 30, false};
  PictureStyle picture;
  bool outlines = true;
  bool synced = true;                     // --no-sync: outputs not synced to disk
  int sheet_first = -1, sheet_last = -1;  // --sheet A-B
  std::string html;                       // --html: a one-file configurator of the design
  bool symbols = false;                   // --symbols: the file's names, where defined and used
  std::optional<SolidSettings> solid;     // --solid or --base: STL and 3MF
  std::string cut_sheet_path;             // --cut-sheet: a laser's sheets, SVG or DXF, beside -o
  std::optional<CutSheetSettings> cut_sheet;
};

// Returns the options, or the exit code when the command line was wrong or only asked for help.
std::optional<Options> parse_options(int argc, char** argv, int& exit_code);

}  // namespace anygeo::cli
