// `--sweep`: a rule file run once per combination of parameter values, each compiled as -D would
// compile it, into a file per variant, one labelled contact sheet, or a table or line per variant.
#pragma once

#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "cli/options.hpp"

namespace anygeo::cli {

// The float32 values of one sweep, FROM first and TO last.
std::vector<float> sweep_values(const Sweep& sweep);
// Every combination, the first sweep varying slowest: the parameters of each variant, in sweep order.
std::vector<std::vector<ParamOverride>> sweep_variants(const std::vector<Sweep>& sweeps);
// "w1 = 0.4, w2 = 0.5": each value as the shortest text that reads back to the same float32.
std::string variant_label(const std::vector<ParamOverride>& variant);
// The pattern with each {NAME} replaced by the variant's value ("out/{w1}.obj" -> "out/0.4.obj").
std::string variant_path(const std::string& pattern, const std::vector<ParamOverride>& variant);

// Runs every variant in order (each with all of --threads), as the options ask; the exit code.
int run_sweep(const Options& o);

}  // namespace anygeo::cli
