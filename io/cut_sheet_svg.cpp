// A cut sheet as SVG in millimetres: a layer (Inkscape's, which LightBurn and most laser software
// read as groups) for each of the sheets' edges, the cuts and the engraved labels, each in the
// colour laser software maps to an operation: red cuts, blue engraves, grey is reference only.
#include <fmt/format.h>

#include "io/cut_sheet.hpp"
#include "io/xml_text.hpp"

namespace anygeo {

void write_cut_sheet_svg(const CutSheet& sheet, const std::string& title, AtomicFile& file) {
  const double width = sheet.sheets ? sheet.sheet_x(sheet.sheets - 1) + sheet.width : sheet.width;
  const double height = sheet.height;
  // y runs down in SVG, up on the sheet.
  const auto point = [&](const Point2& p) { return fmt::format("{:.3f} {:.3f}", p[0], height - p[1]); };
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
      "width=\"{0:.3f}mm\" height=\"{1:.3f}mm\" viewBox=\"0 0 {0:.3f} {1:.3f}\">\n"
      "<title>{2}</title>\n"
      "<g id=\"sheets\" inkscape:groupmode=\"layer\" inkscape:label=\"sheets (reference, not cut)\" fill=\"none\" "
      "stroke=\"#808080\" stroke-width=\"0.1\">\n",
      width, height, xml_escaped(title));
  for (std::size_t s = 0; s < sheet.sheets; ++s)
    out += fmt::format("<rect x=\"{:.3f}\" y=\"0\" width=\"{:.3f}\" height=\"{:.3f}\"/>\n", sheet.sheet_x(s),
                       sheet.width, sheet.height);
  out +=
      "</g>\n<g id=\"cut\" inkscape:groupmode=\"layer\" inkscape:label=\"cut\" fill=\"none\" stroke=\"#ff0000\" "
      "stroke-width=\"0.1\">\n";
  for (const CutPanel& panel : sheet.panels) {
    for (const Loop& loop : panel.cuts) {
      out += "<path d=\"M";
      for (std::size_t i = 0; i < loop.size(); ++i) out += (i ? " L" : "") + point(loop[i]);
      out += " Z\"/>\n";
    }
    if (out.size() > (1 << 20)) {
      file.write(out);
      out.clear();
    }
  }
  out += fmt::format(
      "</g>\n<g id=\"engrave\" inkscape:groupmode=\"layer\" inkscape:label=\"engrave\" fill=\"#0000ff\" "
      "stroke=\"none\" font-family=\"sans-serif\" font-size=\"{}\">\n",
      CutSheet::kLabelHeight);
  for (const CutPanel& panel : sheet.panels)
    out += fmt::format("<text x=\"{:.3f}\" y=\"{:.3f}\">{}</text>\n", panel.label_at[0], height - panel.label_at[1],
                       xml_escaped(panel.label));
  out += "</g>\n</svg>\n";
  file.write(out);
}

}  // namespace anygeo
