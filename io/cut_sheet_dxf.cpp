// A cut sheet as DXF in millimetres ($INSUNITS 4): closed LWPOLYLINEs on the layer CUT (red),
// the labels as TEXT on ENGRAVE (blue), the sheets' edges on SHEETS (grey, reference only), as
// laser software (LightBurn, RDWorks) and CAD expect a job's operations kept apart.
#include <dxflib/dl_dxf.h>

#include "io/cut_sheet.hpp"
#include "io/dxf_document.hpp"

namespace anygeo {
namespace {

constexpr int kMillimetres = 4;  // $INSUNITS
constexpr int kRed = 1, kBlue = 5, kGrey = 8;

void write_loop(DL_Dxf& dxf, DL_WriterA& dw, const Loop& loop, const char* layer) {
  dxf.writePolyline(dw, DL_PolylineData(static_cast<int>(loop.size()), 0, 0, 1),
                    DL_Attributes(layer, 256, -1, "BYLAYER", 1.0));
  for (const Point2& p : loop) dxf.writeVertex(dw, DL_VertexData(p[0], p[1], 0, 0));
  dxf.writePolylineEnd(dw);
}

}  // namespace

void write_cut_sheet_dxf(const CutSheet& sheet, AtomicFile& file) {
  DxfDocument document(
      file,
      [](DL_Dxf& dxf, DL_WriterA& dw) {
        dw.tableLayers(4);
        dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
        dxf.writeLayer(dw, DL_LayerData("CUT", 0), DL_Attributes("", kRed, 100, "CONTINUOUS", 1.0));
        dxf.writeLayer(dw, DL_LayerData("ENGRAVE", 0), DL_Attributes("", kBlue, 100, "CONTINUOUS", 1.0));
        dxf.writeLayer(dw, DL_LayerData("SHEETS", 0), DL_Attributes("", kGrey, 100, "CONTINUOUS", 1.0));
        dw.tableEnd();
      },
      kMillimetres);
  DL_Dxf& dxf = document.dxf();
  DL_WriterA& dw = document.writer();
  for (std::size_t s = 0; s < sheet.sheets; ++s) {
    const double x = sheet.sheet_x(s);
    write_loop(dxf, dw, {{x, 0}, {x + sheet.width, 0}, {x + sheet.width, sheet.height}, {x, sheet.height}}, "SHEETS");
  }
  for (const CutPanel& panel : sheet.panels) {
    for (const Loop& loop : panel.cuts) write_loop(dxf, dw, loop, "CUT");
    dxf.writeText(dw,
                  DL_TextData(panel.label_at[0], panel.label_at[1], 0, 0, 0, 0, CutSheet::kLabelHeight, 1, 0, 0, 0,
                              panel.label, "Standard", 0),
                  DL_Attributes("ENGRAVE", 256, -1, "BYLAYER", 1.0));
  }
  document.close();
}

}  // namespace anygeo
