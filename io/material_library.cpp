#include "io/material_library.hpp"

#include <fmt/format.h>

#include <cctype>
#include <set>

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

std::vector<std::string> obj_material_names(const std::vector<std::string>& materials) {
  if (materials.empty()) return {};
  std::vector<std::string> names(materials.size());
  std::set<std::string> taken;
  const auto unique = [&](std::string name) {
    const std::string base = name;
    for (int n = 2; !taken.insert(name).second; ++n) name = fmt::format("{}_{}", base, n);
    return name;
  };
  // The materials' own names first, so that the faces of none yield.
  for (std::size_t m = 1; m < materials.size(); ++m) {
    std::string name = materials[m];
    for (char& c : name)
      if (std::isspace(static_cast<unsigned char>(c))) c = '_';
    names[m] = unique(std::move(name));
  }
  names[0] = unique("default");
  return names;
}

std::string material_library(const std::vector<std::string>& materials, const std::string& comment) {
  std::string text = "# " + comment + "\n";
  const std::vector<std::string> names = obj_material_names(materials);
  for (std::uint32_t m = 0; m < materials.size(); ++m) {
    const Rgb c = material_color(m);
    text += fmt::format("newmtl {}\nKd {} {} {}\n", names[m], c.r, c.g, c.b);
  }
  return text;
}

}  // namespace anygeo
