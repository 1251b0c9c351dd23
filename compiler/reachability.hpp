// Which rules the start shape's faces can reach, generation after generation: through the rules
// offered each size that some face has (any of them, whatever the guards say) and the labels of the
// children of the rules reached. Where the file writes its start shape, a rule that none of its
// start faces' descendants can reach is a warning: written for faces the file never makes. A file
// without one (whose start is the seed's quad) is often run on a mesh (--start), whose faces may
// be of any size: it is not judged. A mesh may reach any rule, as the warning says.
#pragma once

#include "compiler/diagnostics.hpp"
#include "compiler/linker.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

// Warns, at the rule's name (or its import), of each rule in `linked` that is offered faces of its
// size or named by a label, but that no face grown from the start the file writes reaches. Rules
// never offered any face at all are the linker's (warn_unreached).
void warn_of_rules_the_start_cannot_reach(const LinkedSubdivision& linked, const Subdivision& compiled,
                                          Diagnostics& diagnostics);

}  // namespace anygeo
