// Pictures of a generation, drawn with Cairo: PNG renders (shaded, depth-sorted, outlined, with
// a legend; white as in the seed, or its dark night view) and contact sheets of several
// generations side by side, as the seed's category pages show them.
#pragma once

#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/palette.hpp"
#include "io/projection.hpp"
#include "io/scene.hpp"

namespace anygeo {

struct SheetTile {
  const Scene* scene;
  const Coloring* coloring;
  std::string label;  // "w1 = 0.4": named in place of the generation, which the title then gives
};

void write_png(const Scene& scene, const Coloring& coloring, const View& view, const PictureStyle& style,
               AtomicFile& file);
// Tiles in a grid (three across for six), each labelled with its generation (or its own label) and
// face count.
void write_contact_sheet(const std::vector<SheetTile>& tiles, const View& view, const PictureStyle& style,
                         AtomicFile& file);

}  // namespace anygeo
