// What a part of a run split across machines (`anygeo-run --part K/N`) says of itself: written
// beside its file as FILE.part, and into its `--stats --format json` document as "part". It holds
// what a merge needs to join the parts into the whole run's file and statistics, exactly, and to
// refuse parts that are not of one run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/json.hpp"

#include "io/mesh_sink.hpp"
#include "runtime/stats.hpp"

namespace anygeo {

struct PartManifest {
  int index = 1, count = 1;                               // part K of N
  std::uint64_t first_unit = 0, end_unit = 0, units = 0;  // its slice of the run's units of work
  std::string identity;  // a hash of what was run: compiled rules, start faces, generation, options
  std::string file;      // the rule file, as the command line named it
  std::string run;       // what was run, for people: "rules/q3_t5.rules, generation 9, -D w=0.3"
  int generation = 0;
  std::vector<std::string> rule_names;
  std::vector<std::string> materials;  // by index, 0 ""; empty where the program has none
  // The part's file; the format is empty when the part wrote none (statistics only).
  std::string format;  // "obj", "ply", "dxf"
  std::string comment;
  Weld weld = Weld::unit;
  bool outlines = true;
  std::uint64_t vertices = 0, faces = 0;  // OBJ and PLY; DXF: faces are its 3DFACE entities
  std::uint64_t lines = 0;                // DXF: LINE entities
  std::uint64_t first_handle = 0;         // DXF: the first entity's handle
  bool measured = false;                  // the extremes were gathered (--stats)
  std::vector<GenerationStats> stats;     // of the part's faces, generation by generation
  double seconds = 0;                     // the part's wall clock
};

// As one JSON object; floats as their bits, so that they read back exactly.
Json manifest_json(const PartManifest& manifest);
std::string manifest_text(const PartManifest& manifest);  // its one-line text, as FILE.part holds it
// Throws std::runtime_error naming `name` for a value or text that is no manifest.
PartManifest manifest_of(const Json& value, const std::string& name);
PartManifest parse_manifest(const std::string& text, const std::string& name);
// The manifest of a part: FILE.part beside a part's file, or the "part" member of a part's
// `--stats --format json` document (a .json). Throws std::runtime_error naming what is missing.
PartManifest read_manifest(const std::string& part);
// Writes FILE.part, whole or not at all.
void write_manifest(const std::string& file, const PartManifest& manifest);

}  // namespace anygeo
