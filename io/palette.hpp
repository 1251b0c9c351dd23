// What the pictures of a generation share, drawn as PNG (io/picture.hpp) or as SVG: the title,
// the colours of day and night, the width of outlines.
#pragma once

#include <cstddef>
#include <string>

#include "io/colors.hpp"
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

}  // namespace anygeo
