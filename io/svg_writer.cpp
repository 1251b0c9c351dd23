#include "io/svg_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/projection.hpp"

namespace anygeo {

static std::string hex(Rgb c, double k = 1) {
  auto byte = [&](float v) { return static_cast<int>(std::lround(std::clamp(v * k, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

static std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

void write_svg(const Scene& scene, const Coloring& coloring, const PictureStyle& style, AtomicFile& file) {
  const Projection projection(scene, View{}, style.width, style.height, std::min(style.width, style.height) * 0.04);
  const bool night = style.night;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n"
      "<title>{2}</title>\n<rect width=\"100%\" height=\"100%\" fill=\"{3}\"/>\n"
      "<g stroke=\"{4}\" stroke-opacity=\"{5}\" stroke-width=\"{6:.3g}\" stroke-linejoin=\"round\">\n",
      style.width, style.height, escape(style.title), night ? "#090b12" : "#ffffff", night ? "#ffd180" : "#0d0d14",
      style.outlines ? (night ? 0.75 : 0.45) : 0.0,
      std::clamp(std::min(style.width, style.height) / std::sqrt(std::max<double>(scene.face_count(), 1)) / 12, 0.2, 1.2));
  for (std::uint32_t f : projection.painter_order()) {
    out += "<polygon points=\"";
    for (std::uint32_t c = scene.starts[f]; c < scene.starts[f + 1]; ++c) {
      const auto s = projection.screen(scene.corners[c]);
      out += fmt::format("{}{:.2f},{:.2f}", c == scene.starts[f] ? "" : " ", s[0], s[1]);
    }
    const double k = night ? 0.12 + 0.25 * projection.light(f) : 0.45 + 0.55 * projection.light(f);
    out += fmt::format("\" fill=\"{}\"/>\n", hex(coloring.of(f), k));
    if (out.size() > (1 << 20)) {
      file.write(out);
      out.clear();
    }
  }
  out += "</g>\n</svg>\n";
  file.write(out);
}

}  // namespace anygeo
