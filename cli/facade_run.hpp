// `anygeo-run FACADE.facade -o OUT`: compiles a facade, runs each panel's subdivision to its
// generation, places its faces on the panel and writes them all into one file.
#pragma once

#include <string>

#include "cli/options.hpp"

namespace anygeo::cli {

int run_facade(const Options& o);

}  // namespace anygeo::cli
