// `anygeo-run FILE --html DESIGN.html`: the design the command line gives (the file and what it
// imports, -g, -D, --seed, --view) as a one-file configurator: the page scripts/site builds
// (build-site/configurator.html, or the one ANYGEO_CONFIGURATOR names), with the design put in.
// It opens with a double-click, offline, in any browser (docs/configurator.md).
#pragma once

#include "cli/options.hpp"

namespace anygeo::cli {

int write_configurator(const Options& o);

}  // namespace anygeo::cli
