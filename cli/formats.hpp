// Output formats, chosen by the file's extension, and what a designer should expect of each.
#pragma once

#include <string>

namespace anygeo::cli {

enum class Format { none, obj, ply, dxf, glb, svg, png };

// Throws std::runtime_error, listing the formats, for an extension it does not know.
Format format_of(const std::string& path);
const char* format_name(Format format);
// Bytes per corner of Subdivision 43 at generation 5 to 10, measured: enough to say "about".
double bytes_per_corner(Format format);

}  // namespace anygeo::cli
