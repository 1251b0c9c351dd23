#include "io/svg_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/palette.hpp"
#include "io/projection.hpp"
#include "io/xml_text.hpp"

namespace anygeo {

static std::string hex(Rgb c, double k = 1) {
  auto byte = [&](float v) { return static_cast<int>(std::lround(std::clamp(v * k, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

void write_svg(const Scene& scene, const Coloring& coloring, const PictureStyle& style, AtomicFile& file) {
  const Projection projection(scene, View{}, style.width, style.height, std::min(style.width, style.height) * 0.04);
  const Palette& p = palette(style);
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"{3}\"/>\n"
      "<g stroke=\"{4}\" stroke-opacity=\"{5}\" stroke-width=\"{6:.3g}\" stroke-linejoin=\"round\">\n",
      style.width, style.height, xml_escaped(title_of(style, scene)), hex(p.background), hex(p.outline),
      style.outlines ? p.outline_alpha : 0.0, outline_width(style.width, style.height, scene.face_count()));
  for (std::uint32_t f : projection.painter_order()) {
    out += "<polygon points=\"";
    for (std::uint32_t c = scene.starts[f]; c < scene.starts[f + 1]; ++c) {
      const auto s = projection.screen(scene.faces.positions[c]);
      out += fmt::format("{}{:.2f},{:.2f}", c == scene.starts[f] ? "" : " ", s[0], s[1]);
    }
    out += fmt::format("\" fill=\"{}\"/>\n", hex(coloring.of(f), p.shade(projection.light(f))));
    if (out.size() > (1 << 20)) {
      file.write(out);
      out.clear();
    }
  }
  out += "</g>\n</svg>\n";
  file.write(out);
}

}  // namespace anygeo
