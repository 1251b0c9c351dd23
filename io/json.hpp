// anygeo's one JSON flavour and its one writer: every machine-readable document (statistics,
// counts, diagnostics, check reports, part manifests, the studio's answers) is a Json value,
// its keys in the order they are written, until it leaves the process as text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace anygeo {

using Json = nlohmann::ordered_json;

// Compact with indent < 0, else indented by so many spaces. Rule files may hold bytes that are
// not UTF-8 (in a name a message quotes): replaced, never thrown.
std::string json_text(const Json& value, int indent = -1);

}  // namespace anygeo
