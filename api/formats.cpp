// Output formats, chosen by the file's extension, and what a designer should expect of each.
#include "api/anygeo.hpp"

#include <stdexcept>

namespace anygeo {

namespace {
struct FormatInfo {
  Format format;
  const char* extension;
  const char* name;
  double bytes_per_corner;  // measured on Subdivision 43 (OBJ g9, PLY g10, the others g5)
};
constexpr FormatInfo kFormats[] = {
    {Format::obj, ".obj", "OBJ", 22.9}, {Format::ply, ".ply", "PLY", 9.2}, {Format::dxf, ".dxf", "DXF", 330},
    {Format::glb, ".glb", "glTF", 45},  {Format::svg, ".svg", "SVG", 32},  {Format::png, ".png", "PNG", 0},
};
}  // namespace

Format format_of(const std::string& path) {
  if (path.empty()) return Format::none;
  for (const FormatInfo& f : kFormats)
    if (path.size() > 4 && path.ends_with(f.extension)) return f.format;
  throw std::runtime_error(path + ": unknown output format; the formats are .obj .ply .dxf .glb .svg .png");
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
