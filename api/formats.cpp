// Output formats, chosen by the file's extension, and what a designer should expect of each.
#include "api/anygeo.hpp"

#include <stdexcept>
#include <string>

namespace anygeo {

namespace {
struct FormatInfo {
  Format format;
  const char* extension;
  const char* name;
  double bytes_per_corner;  // measured on Subdivision 43 (OBJ g9, PLY g10, STL and 3MF of shells g7, the others g5)
  const char* left_out;     // why this build has no writer for it, or null
};
// A build without the system writers (WebAssembly) has no Cairo and no dxflib.
constexpr bool kSystemWriters = ANYGEO_SYSTEM_WRITERS;
constexpr FormatInfo kFormats[] = {
    {Format::obj, ".obj", "OBJ", 22.9, nullptr},
    {Format::ply, ".ply", "PLY", 9.2, nullptr},
    {Format::dxf, ".dxf", "DXF", 330, kSystemWriters ? nullptr : "it is written with dxflib"},
    {Format::glb, ".glb", "glTF", 45, nullptr},
    {Format::svg, ".svg", "SVG", 32, nullptr},
    {Format::png, ".png", "PNG", 0, kSystemWriters ? nullptr : "it is drawn with Cairo"},
    {Format::stl, ".stl", "STL", 146, nullptr},
    {Format::threemf, ".3mf", "3MF", 257, nullptr},
};

// The extensions this build writes, as the errors list them: ".obj .ply ...".
std::string formats_here() {
  std::string list;
  for (const FormatInfo& f : kFormats)
    if (!f.left_out) {
      if (!list.empty()) list += ' ';
      list += f.extension;
    }
  return list;
}
}  // namespace

Format format_of(const std::string& path) {
  if (path.empty()) return Format::none;
  for (const FormatInfo& f : kFormats)
    if (path.size() > 4 && path.ends_with(f.extension)) {
      if (f.left_out)
        throw std::runtime_error(path + ": this build of anygeo writes no " + f.name + " (" + f.left_out +
                                 ", which the WebAssembly build goes without); the formats here are " + formats_here());
      return f.format;
    }
  throw std::runtime_error(path + ": unknown output format; the formats are " + formats_here());
}

const char* format_name(Format format) {
  for (const FormatInfo& f : kFormats)
    if (f.format == format) return f.name;
  return "";
}

double bytes_per_corner(Format format) {
  for (const FormatInfo& f : kFormats)
    if (f.format == format) return f.bytes_per_corner;
  return 0;
}

}  // namespace anygeo
