#include "io/dxf_sink.hpp"

#include <dxflib/dl_dxf.h>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <set>

#include "io/colors.hpp"
#include "runtime/face_geometry.hpp"

namespace anygeo {

std::string DxfSink::layer(std::uint32_t rule) const {
  return fmt::format("g{}_{}", generation_, rule == kStartShape ? std::string("start") : rule_names_[rule]);
}

// A material's name as a layer's: without the characters DXF forbids in one.
static std::string material_layer(const std::string& name) {
  std::string layer = name;
  for (char& c : layer)
    if (std::strchr("<>/\\\":;?*|=`", c) || static_cast<unsigned char>(c) < 32) c = '_';
  return layer;
}

std::string DxfSink::layer(std::uint32_t rule, std::uint32_t material) const {
  if (material == kNoMaterial || material >= materials_.size()) return layer(rule);
  return material_layer(materials_[material]);
}

DxfSink::DxfSink(const std::vector<std::string>& rule_names, const std::vector<std::string>& materials, int generation)
    : rule_names_(rule_names), materials_(materials), generation_(generation) {}

DxfSink::DxfSink(AtomicFile& file, const std::vector<std::string>& rule_names,
                 const std::vector<std::string>& materials, int generation, bool outlines)
    : rule_names_(rule_names), materials_(materials), generation_(generation), outlines_(outlines) {
  document_ = std::make_unique<DxfDocument>(file, [&](DL_Dxf& dxf, DL_WriterA& dw) { write_layers(dxf, dw); });
}

// Layer 0, one for the start shape's faces, one per rule; AutoCAD colours 1 to 6 in turn. Then
// one per material (two that read alike as layers are one), in the pictures' colour of it.
void DxfSink::write_layers(DL_Dxf& dxf, DL_WriterA& dw) {
  std::set<std::string> layers{"0", layer(kStartShape)};
  for (std::uint32_t r = 0; r < rule_names_.size(); ++r) layers.insert(layer(r));
  std::vector<std::uint32_t> material_layers;
  for (std::uint32_t m = 1; m < materials_.size(); ++m)
    if (layers.insert(layer(0, m)).second) material_layers.push_back(m);
  dw.tableLayers(static_cast<int>(rule_names_.size() + material_layers.size()) + 2);
  dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf.writeLayer(dw, DL_LayerData(layer(kStartShape), 0), DL_Attributes("", 8, 100, "CONTINUOUS", 1.0));
  for (std::uint32_t r = 0; r < rule_names_.size(); ++r)
    dxf.writeLayer(dw, DL_LayerData(layer(r), 0),
                   DL_Attributes("", 1 + static_cast<int>(r % 6), 100, "CONTINUOUS", 1.0));
  for (std::uint32_t m : material_layers) {
    const Rgb c = material_color(m);
    const auto byte = [](float v) { return static_cast<int>(std::lround(v * 255)); };
    const int rgb = byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
    dxf.writeLayer(dw, DL_LayerData(layer(0, m), 0),
                   DL_Attributes("", 1 + static_cast<int>((m - 1) % 6), rgb, 100, "CONTINUOUS", 1.0));
  }
  dw.tableEnd();
}

DxfSink::~DxfSink() = default;

void DxfSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != generation_) return;
  for (std::size_t i = begin; i < begin + count; ++i) {
    for (int c = 0; c < batch.size(); ++c) columns_.positions.push_back(corner_of(batch, i, c));
    columns_.face_sizes.push_back(static_cast<std::uint8_t>(batch.size()));
    columns_.rule.push_back(batch.rule()[i]);
    if (!materials_.empty()) columns_.material.push_back(batch.material()[i]);
  }
}

std::unique_ptr<Sink> DxfSink::fork() {
  return std::unique_ptr<Sink>(new DxfSink(rule_names_, materials_, generation_));
}

void DxfSink::join(Sink& sink) {
  auto& part = static_cast<DxfSink&>(sink);
  DL_Dxf& dxf = document_->dxf();
  DL_WriterA& dw = document_->writer();
  std::size_t at = 0;
  for (std::size_t f = 0; f < part.columns_.face_sizes.size(); ++f) {
    const std::uint32_t material = part.columns_.material.empty() ? kNoMaterial : part.columns_.material[f];
    const DL_Attributes attributes(layer(part.columns_.rule[f], material), 256, -1, "BYLAYER", 1.0);
    const auto* p = &part.columns_.positions[at];
    const std::uint32_t size = part.columns_.face_sizes[f];
    for (std::uint32_t k = 1; k + 1 < size; ++k) {
      const auto &a = p[0], &b = p[k], &c = p[k + 1];
      dxf.write3dFace(dw, DL_3dFaceData(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], c[0], c[1], c[2], 0.0),
                      attributes);
      ++faces_;
    }
    if (outlines_)
      for (std::uint32_t k = 0; k < size; ++k) {
        const auto &a = p[k], &b = p[(k + 1) % size];
        dxf.writeLine(dw, DL_LineData(a[0], a[1], a[2], b[0], b[1], b[2]), attributes);
        ++lines_;
      }
    at += size;
  }
  part.columns_.positions.clear();
  part.columns_.face_sizes.clear();
  part.columns_.rule.clear();
  part.columns_.material.clear();
}

void DxfSink::close() { document_->close(); }

}  // namespace anygeo
