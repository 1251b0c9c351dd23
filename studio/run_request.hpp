// What the page asks to run or export (the body of /api/run and /api/export), and the editor's
// text compiled as if it were the file at its path: imports read from disk, confined to the workspace.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "api/documents.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

struct RunRequest {
  std::string path;  // relative to the workspace
  std::string text;
  int generation = 0;
  std::vector<ParamOverride> defines;
  std::string channel;
  std::uint64_t sequence = 0;  // orders a channel's runs; 0: by arrival
  std::uint64_t seed = 0;      // --seed: what `random` draws from
  std::optional<std::uint64_t> max_faces;
  std::string format;                   // exports only
  std::optional<std::string> color_by;  // exports only
  // STL and 3MF exports: {"thickness": T} or {"base": Z}, and "frame", "units", "scale" as
  // anygeo-run's --solid, --base, --frame-width, --units and --scale.
  std::optional<SolidSettings> solid;
  // SVG and DXF exports as a laser's cut sheets: "frame", "units", "scale" and the sheet's
  // "width" and "height" in mm, as --frame-width, --units, --scale and --sheet-size.
  std::optional<CutSheetSettings> cut_sheet;
};

// Throws Refusal (400) for a body that is not such a request, or (403) for a path outside.
RunRequest parse_run_request(const std::string& body, const Workspace& workspace);

Compilation<Program> compile_program(const RunRequest& request, const Workspace& workspace);
// The request's rule file compiled, with its names for the page's hover and completion (analyze).
Analysis analyze_program(const RunRequest& request, const Workspace& workspace);
Compilation<Facade> compile_facade(const RunRequest& request, const Workspace& workspace);

// What anygeo-run prints for a compilation: its diagnostics, then "N errors in PATH" when it failed.
template <typename T>
std::string printed_diagnostics(const Compilation<T>& compiled, const std::string& path) {
  std::string text = compiled.text;
  if (!compiled.value)
    text += std::to_string(compiled.errors) + (compiled.errors == 1 ? " error in " : " errors in ") + path + "\n";
  return text;
}

// The compiled file, or a Refusal (400) whose message is its diagnostics as printed.
template <typename T>
const T& compiled_or_refused(const Compilation<T>& compiled, const RunRequest& request) {
  if (!compiled.value) throw Refusal(400, printed_diagnostics(compiled, request.path));
  return *compiled.value;
}

// "anygeo-run rules/q3_t5.rules -g 5 -D w1=0.5", run in the workspace; `extra` goes last ("-o g5.dxf").
std::string equivalent_command(const RunRequest& request, const std::string& extra = {});

}  // namespace anygeo::studio
