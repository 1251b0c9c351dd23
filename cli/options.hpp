// The command line of anygeo-run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/checker.hpp"
#include "runtime/scheduler.hpp"

namespace anygeo::cli {

// Faces an output file may hold unless --max-faces says otherwise: generation 8 of Subdivision 43
// (1.1 million faces, about 60 MB of OBJ) passes, generation 9 must be asked for.
inline constexpr std::uint64_t kDefaultMaxOutputFaces = 5'000'000;

// Past this, counts of the seed's own subdivisions overflow 64 bits.
inline constexpr int kMaxGenerations = 24;

struct Options {
  std::string rule_file;
  int generations = 0;
  std::string output;
  bool stats = false;
  bool dump = false;
  std::vector<ParamOverride> defines;
  Unmatched unmatched = Unmatched::keep;
  std::uint64_t max_faces = kDefaultMaxOutputFaces;
};

// Returns the options, or the exit code when the command line was wrong or only asked for help.
std::optional<Options> parse_options(int argc, char** argv, int& exit_code);

}  // namespace anygeo::cli
