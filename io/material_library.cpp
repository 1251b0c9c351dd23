#include "io/material_library.hpp"

#include <fmt/format.h>

#include <cctype>

#include "io/colors.hpp"

namespace anygeo {

std::string material_library_path(const std::string& obj_path) {
  const std::size_t slash = obj_path.find_last_of('/');
  const std::size_t dot = obj_path.find_last_of('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_extension ? obj_path.substr(0, dot) : obj_path) + ".mtl";
}

std::string material_library_line(const std::string& obj_path) {
  const std::string library = material_library_path(obj_path);
  return "mtllib " + library.substr(library.find_last_of('/') + 1) + "\n";
}

std::string obj_material_name(const std::vector<std::string>& materials, std::uint32_t material) {
  if (material == 0 || material >= materials.size()) return "default";
  std::string name = materials[material];
  for (char& c : name)
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::string material_library(const std::vector<std::string>& materials, const std::string& comment) {
  std::string text = "# " + comment + "\n";
  for (std::uint32_t m = 0; m < materials.size(); ++m) {
    const Rgb c = material_color(m);
    text += fmt::format("newmtl {}\nKd {} {} {}\n", obj_material_name(materials, m), c.r, c.g, c.b);
  }
  return text;
}

}  // namespace anygeo
