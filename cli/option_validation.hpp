// What anygeo-run's declarations cannot check alone: the values with a form of their own (-D, --sweep,
// --view, --size, --sheet, --frame, --part) and the options that make no sense together.
#pragma once

#include <optional>
#include <string>

#include "cli/option_declarations.hpp"
#include "cli/options.hpp"

namespace anygeo::cli {

// Reads `raw` into `options`; the first refusal, saying why, when the command line is wrong.
std::optional<std::string> validate_options(const RawOptions& raw, Options& options);

}  // namespace anygeo::cli
