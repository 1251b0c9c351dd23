// An OBJ's materials: the `.mtl` library written beside it (Blender, assimp and most tools look
// for it by the `mtllib` line's name, in the OBJ's own folder) and the names `usemtl` gives them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace anygeo {

// "out/g6.obj" -> "out/g6.mtl".
std::string material_library_path(const std::string& obj_path);
// The OBJ's line naming it, by its name alone (it lies beside the OBJ): "mtllib g6.mtl\n".
std::string material_library_line(const std::string& obj_path);
// The names in `newmtl` and `usemtl`, one per material, 0 first (none for a program without): the
// material's own, its white space made '_' (readers split the line at it); faces of no material
// are "default", declared like the others, so that a reader that met `usemtl brass` before them
// does not give them brass.
// Names that would then be the same (a material called "default", "a b" beside "a_b") get "_2",
// "_3", ...: two materials are never one in the file.
std::vector<std::string> obj_material_names(const std::vector<std::string>& materials);
// `newmtl` and its diffuse colour (the pictures' colour of that material) for every material, 0 first.
std::string material_library(const std::vector<std::string>& materials, const std::string& comment);

}  // namespace anygeo
