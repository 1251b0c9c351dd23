#include "io/picture.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <stdexcept>

#include "api/anygeo.hpp"

namespace anygeo {

namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void set(cairo_t* cr, Rgb c, double alpha = 1) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

void text(cairo_t* cr, double x, double y, double size, const std::string& s, Rgb color) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  set(cr, color);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

// The scene fitted into the box (x, y, w, h).
void draw_scene(cairo_t* cr, double x, double y, double w, double h, const Scene& scene, const Coloring& coloring,
                const View& view, const PictureStyle& style) {
  const Palette& p = palette(style);
  const Projection projection(scene, view, w, h, std::min(w, h) * 0.04);
  const std::vector<std::uint32_t> order = projection.painter_order();
  const double line = outline_width(w, h, scene.face_count());
  cairo_save(cr);
  cairo_translate(cr, x, y);
  // Outlines are drawn as fills, not strokes (stroking costs Cairo three times as much): the face
  // in the joint colour, then the face itself shrunk towards its centre by the joint's width.
  std::vector<std::array<double, 2>> points;
  auto fill_polygon = [&](double shrink) {
    double cx = 0, cy = 0;
    for (const auto& q : points) cx += q[0], cy += q[1];
    cx /= points.size();
    cy /= points.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      double px = points[i][0], py = points[i][1];
      if (shrink > 0) {
        const double dx = px - cx, dy = py - cy, d = std::sqrt(dx * dx + dy * dy);
        const double k = d > shrink ? (d - shrink) / d : 0;
        px = cx + dx * k, py = cy + dy * k;
      }
      i == 0 ? cairo_move_to(cr, px, py) : cairo_line_to(cr, px, py);
    }
    cairo_close_path(cr);
    cairo_fill(cr);
  };
  for (std::uint32_t f : order) {
    points.clear();
    for (std::uint32_t c = scene.starts[f]; c < scene.starts[f + 1]; ++c)
      points.push_back(projection.screen(scene.faces.positions[c]));
    const Rgb base = coloring.of(f);
    const double k = p.shade(projection.light(f));
    const Rgb fill{static_cast<float>(base.r * k), static_cast<float>(base.g * k), static_cast<float>(base.b * k)};
    if (style.outlines) {
      const double a = p.outline_alpha;
      cairo_set_source_rgb(cr, fill.r * (1 - a) + p.outline.r * a, fill.g * (1 - a) + p.outline.g * a,
                           fill.b * (1 - a) + p.outline.b * a);
      fill_polygon(0);
    }
    set(cr, fill);
    fill_polygon(style.outlines ? line : 0);
  }
  cairo_restore(cr);
}

double text_width(cairo_t* cr, double size, const std::string& s) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, s.c_str(), &extents);
  return extents.x_advance;
}

// The legend's title, then its categories listed down from (x, y), or along the same line when
// `in_a_row` (a contact sheet's title band); a ramp is drawn under its title either way.
void draw_legend(cairo_t* cr, const Legend& legend, const PictureStyle& style, double x, double y, double em,
                 bool in_a_row = false) {
  const Palette& p = palette(style);
  text(cr, x, y + em, em, legend.title, p.ink);
  if (legend.ramp) {
    y += 1.6 * em;
    const double width = 10 * em;
    for (int i = 0; i < 100; ++i) {
      set(cr, Coloring::ramp(i / 99.0f));
      cairo_rectangle(cr, x + width * i / 100, y, width / 100 + 0.5, em);
      cairo_fill(cr);
    }
    text(cr, x, y + 2.2 * em, 0.8 * em, legend.entries[0].first, p.ink);
    text(cr, x + width - 3 * em, y + 2.2 * em, 0.8 * em, legend.entries[1].first, p.ink);
    return;
  }
  if (in_a_row) {
    x += text_width(cr, em, legend.title) + 1.5 * em;
  } else {
    y += 1.6 * em;
  }
  for (const auto& [label, color] : legend.entries) {
    set(cr, color);
    cairo_rectangle(cr, x, y + (in_a_row ? 0.1 * em : 0), em, em);
    cairo_fill(cr);
    text(cr, x + 1.5 * em, y + 0.85 * em + (in_a_row ? 0.1 * em : 0), 0.9 * em, label, p.ink);
    if (in_a_row) {
      x += 1.5 * em + text_width(cr, 0.9 * em, label) + 1.5 * em;
    } else {
      y += 1.4 * em;
    }
  }
}

// Cairo's stream of PNG bytes into the file; the file's own error (its path and errno's reason) is
// kept for after, as Cairo's status says only that writing failed.
struct PngStream {
  AtomicFile& file;
  std::exception_ptr error;
};

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  auto& stream = *static_cast<PngStream*>(closure);
  try {
    stream.file.write(data, length);
    return CAIRO_STATUS_SUCCESS;
  } catch (const std::exception&) {
    stream.error = std::current_exception();
    return CAIRO_STATUS_WRITE_ERROR;
  }
}

// A blank picture of the style's size and background, with its text size (em).
struct Canvas {
  Surface surface;
  Context cr;
  const Palette& palette;
  double em;
};

Canvas make_canvas(const PictureStyle& style) {
  if (style.width < 16 || style.height < 16 || style.width > 20000 || style.height > 20000)
    throw std::runtime_error(
        fmt::format("--size {}x{}: a picture is 16 to 20000 pixels a side", style.width, style.height));
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, style.width, style.height), cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot make the picture");
  Context cr(cairo_create(surface.get()), cairo_destroy);
  const Palette& colours = palette(style);
  set(cr.get(), colours.background);
  cairo_paint(cr.get());
  return {std::move(surface), std::move(cr), colours, std::max(11.0, std::min(style.width, style.height) / 60.0)};
}

void finish(cairo_surface_t* surface, AtomicFile& file) {
  cairo_surface_flush(surface);
  PngStream stream{file, nullptr};
  if (cairo_surface_write_to_png_stream(surface, write_to_file, &stream) != CAIRO_STATUS_SUCCESS) {
    if (stream.error) std::rethrow_exception(stream.error);
    throw std::runtime_error(file.target() + ": cannot write the PNG");
  }
}

}  // namespace

void write_png(const Scene& scene, const Coloring& coloring, const View& view, const PictureStyle& style,
               AtomicFile& file) {
  Canvas canvas = make_canvas(style);
  cairo_t* cr = canvas.cr.get();
  const double em = canvas.em;
  draw_scene(cr, 0, 0, style.width, style.height - 2 * em, scene, coloring, view, style);
  draw_legend(cr, coloring.legend(), style, em, em, em);
  text(cr, em, style.height - 0.8 * em, 0.9 * em, title_of(style, scene), canvas.palette.ink);
  finish(canvas.surface.get(), file);
}

void write_contact_sheet(const std::vector<SheetTile>& tiles, const View& view, const PictureStyle& style,
                         AtomicFile& file) {
  Canvas canvas = make_canvas(style);
  cairo_t* cr = canvas.cr.get();
  const Palette& p = canvas.palette;
  const double em = canvas.em;
  const int n = static_cast<int>(tiles.size());
  const int columns = n <= 3 ? n : (n + 1) / 2 <= 3 ? (n + 1) / 2 : static_cast<int>(std::ceil(std::sqrt(n)));
  const int rows = (n + columns - 1) / columns;
  const double top = 2.5 * em, label = 2 * em;
  const double w = static_cast<double>(style.width) / columns, h = (style.height - top) / rows;
  text(cr, em, 1.6 * em, 1.1 * em, style.title, p.ink);
  for (int i = 0; i < n; ++i) {
    const int row = i / columns, column = i % columns;
    const double x = column * w, y = top + row * h;
    const Scene& scene = *tiles[i].scene;
    draw_scene(cr, x, y, w, h - label, scene, *tiles[i].coloring, view, style);
    const std::string name = tiles[i].label.empty() ? fmt::format("generation {}", scene.generation) : tiles[i].label;
    text(cr, x + em, y + h - 0.7 * em, 0.9 * em, fmt::format("{}: {} faces", name, to_string(scene.face_count(), true)),
         p.ink);
  }
  if (!tiles.empty())
    draw_legend(cr, tiles.back().coloring->legend(), style, style.width * 0.45, 0.6 * em, 0.9 * em, true);
  finish(canvas.surface.get(), file);
}

}  // namespace anygeo
