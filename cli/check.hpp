// `anygeo-run FILE --check`: verifies the file's `expect` blocks (and those of the rules it
// imports) by running its rules, and reports like a test runner: a line per block, and for each
// failure a located diagnostic. Rule blocks run the rule once on a regular polygon of its size;
// generation blocks run the subdivision from its start shape.
#pragma once

#include <cstdint>

#include "compiler/bytecode.hpp"

namespace anygeo::cli {

// Returns the exit code: 0 when every expectation holds, 1 otherwise (or when there are none).
int check_expectations(const Subdivision& subdivision, std::uint64_t max_faces, int threads);

}  // namespace anygeo::cli
