// The front end in one call: parse, check, link imports, lower. Returns nothing when any error
// was reported; warnings are left in the diagnostics either way.
#pragma once

#include <optional>
#include <vector>

#include "compiler/checker.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/linker.hpp"
#include "program/bytecode.hpp"
#include "program/source.hpp"

namespace anygeo {

std::optional<Subdivision> compile(const Source& source, const std::vector<ParamOverride>& overrides,
                                   Diagnostics& diagnostics, const SourceReader& read = read_rule_text);

}  // namespace anygeo
