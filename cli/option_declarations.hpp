// anygeo-run's options as CLI11 declares them: their names, help and the checks of a single value
// CLI11 makes itself. What needs more than that is read into Options by option_validation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/options.hpp"

namespace anygeo::cli {

// What the command line said where Options holds it in another form, or only once it is checked.
struct RawOptions {
  std::string format = "table", diagnostics = "text", weld = "unit";
  std::vector<std::string> defines, sweeps;
  std::string frame, part, view, size, sheet, units = "mm";
  std::optional<std::string> sheet_size;  // --cut-sheet's, WxH in mm
  std::optional<float> thickness, base, frame_width;
  float scale = 1;
  double min_feature = 0.4;
  bool ascii_stl = false;
  bool drop = false, no_outlines = false, no_sync = false;
};

// Declares every option and flag on `app`, each parsed into `options` or `raw`.
void declare_options(CLI::App& app, Options& options, RawOptions& raw);

}  // namespace anygeo::cli
