// Text as XML's character data and attribute values take it (SVG, 3MF).
#pragma once

#include <string>

namespace anygeo {

// &, <, > and " as entities; line breaks as spaces (an attribute keeps none).
std::string xml_escaped(const std::string& text);

}  // namespace anygeo
