// glTF 2.0 binary (.glb) through tinygltf, for Blender, three.js and the web: each face as its own
// vertices (flat normals, a colour per face from the chosen colouring) fanned into triangles,
// with the face attributes as vertex attributes _RULE (index of the rule that made the face,
// -1 for start faces) and _ROOT (the start face it descends from), and the rule names in extras.
// With materials (by index, 0 none; empty where the program has none): a glTF material per name,
// one primitive per material that has faces, and the names in extras.
#pragma once

#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/scene.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

void write_glb(const Scene& scene, const Coloring& coloring, const std::vector<std::string>& rule_names,
               const std::vector<std::string>& materials, AtomicFile& file);

}  // namespace anygeo
