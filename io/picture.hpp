// Pictures of a generation, drawn with Cairo: PNG renders (shaded, depth-sorted, outlined, with
// a legend; white as in the seed, or its dark night view) and contact sheets of several
// generations side by side, as the seed's category pages show them.
#pragma once

#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/projection.hpp"
#include "io/scene.hpp"

namespace anygeo {

// The title as written: style.title, with the scene's face count when style.count_in_title.
std::string title_of(const PictureStyle& style, const Scene& scene);

// How PNG and SVG pictures colour what they draw.
struct Palette {
  Rgb background, ink, outline;
  double outline_alpha, fill_light, fill_ambient;
  // How bright a face of this light (Projection::light) is drawn.
  double shade(float light) const { return fill_ambient + fill_light * light; }
};
const Palette& palette(const PictureStyle& style);
// The width of outlines for `faces` faces in a box of w x h pixels.
double outline_width(double w, double h, std::size_t faces);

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
