// Joins the parts of a run split across machines into the file the whole run writes, byte for
// byte: OBJ (face lines' vertex numbers moved on by the vertices before), PLY (the header's
// counts; every vertex block, then every face block, its indices moved on) and DXF (entity handles
// numbered on, the OBJECTS section's new handles after them).
#pragma once

#include <string>
#include <vector>

#include "io/part_manifest.hpp"

namespace anygeo {

// `paths` in any order, each a part's file (its manifest beside it, FILE.part) or, with no `out`,
// a part's --stats --format json document. Writes `out` (none: statistics only) whole or not at
// all, and returns the whole run's manifest: part 1 of 1, its counts and statistics the run's.
// Throws std::runtime_error for a missing, repeated or damaged part, or parts of different runs.
PartManifest merge_parts(const std::string& out, const std::vector<std::string>& paths);

}  // namespace anygeo
