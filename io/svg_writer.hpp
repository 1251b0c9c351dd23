// SVG: the front elevation (orthographic, looking at the facade's xy plane), faces filled by the
// chosen colouring, shaded by their normals and stroked, far faces first.
#pragma once

#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/palette.hpp"
#include "io/scene.hpp"

namespace anygeo {

void write_svg(const Scene& scene, const Coloring& coloring, const PictureStyle& style, AtomicFile& file);

}  // namespace anygeo
