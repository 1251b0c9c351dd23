#include "io/dxf_sink.hpp"

#include <dxflib/dl_dxf.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>

#include "io/colors.hpp"
#include "runtime/face_geometry.hpp"

namespace anygeo {
namespace {

// What dxfEOF() writes, the last bytes of every DXF.
constexpr std::string_view kDxfEnd = "  0\nEOF\n";

bool ends_with(const std::string& path, std::string_view end) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  if (!in || size < static_cast<std::streamoff>(end.size())) return false;
  std::string tail(end.size(), '\0');
  in.seekg(size - static_cast<std::streamoff>(end.size()));
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  return in && tail == end;
}

}  // namespace

// dxflib writes the OBJECTS section's dictionaries, layouts and variables without their owners
// (group 330 after the handle), and AutoCAD and ezdxf take such a file for a damaged one. Every
// object there comes after the dictionary that lists it, so this writer notes which dictionary
// holds which handle and writes each object's owner after its handle; the root's owner is 0.
// It also writes reals as dxflib does but without its flush after each one, which made a system
// call of every coordinate (nine tenths of a DXF export's time).
class OwnedObjectsWriter final : public DL_WriterA {
 public:
  using DL_WriterA::DL_WriterA;
  void objects_follow() { objects_ = true; }

  // dxflib's text for AutoCAD 2000: 16 decimals, trailing zeros cut but one kept after the point.
  void dxfReal(int gc, double value) const override {
    char text[400];
    const int length = std::snprintf(text, sizeof text, "%.16f", value);
    const char* point = std::strchr(text, '.');
    int end = length;
    if (point) {
      const int dot = static_cast<int>(point - text);
      end = dot + 2;
      for (int i = dot + 1; i < length; ++i)
        if (text[i] != '0') end = i + 1;
      end = std::min(end, length);
    }
    text[end] = '\0';
    dxfString(gc, text);
  }

  void dxfString(int gc, const char* value) const override {
    DL_WriterA::dxfString(gc, value);
    if (objects_) note(gc, value);
  }
  void dxfString(int gc, const std::string& value) const override {
    DL_WriterA::dxfString(gc, value);
    if (objects_) note(gc, value);
  }

 private:
  void note(int gc, const std::string& value) const {
    if (gc == 0) {
      listing_ = value == "DICTIONARY" || value == "ACDBDICTIONARYWDFLT";
    } else if (gc == 5) {
      handle_ = value;
      const auto owner = owners_.find(value);
      DL_WriterA::dxfString(330, owner == owners_.end() ? std::string("0") : owner->second);
    } else if (gc == 350 && listing_) {
      owners_.emplace(value, handle_);
    }
  }

  bool objects_ = false;
  // dxflib's writing functions are const, and call these through a const writer.
  mutable bool listing_ = false;  // the object being written is a dictionary
  mutable std::string handle_;
  mutable std::map<std::string, std::string> owners_;
};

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
    : rule_names_(rule_names),
      materials_(materials),
      generation_(generation),
      outlines_(outlines),
      dxf_(std::make_unique<DL_Dxf>()),
      file_(&file) {
  // DL_Dxf writes AutoCAD 2000 (AC1015) unless out() is asked for another version.
  writer_ = std::make_unique<OwnedObjectsWriter>(file.temporary_path().c_str(), DL_Codes::AC1015);
  if (writer_->openFailed()) throw std::runtime_error(file.target() + ": cannot write");
  DL_WriterA& dw = *writer_;
  dxf_->writeHeader(dw);
  dw.sectionEnd();
  dw.sectionTables();
  dxf_->writeVPort(dw);
  dw.tableLinetypes(3);
  dxf_->writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf_->writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf_->writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dw.tableEnd();
  write_layers(dw);
  dw.tableStyle(1);
  // Named "Standard", as dxflib expects: only then does it keep the style's handle, which the
  // DIMSTYLE below refers to (without it the reference is whatever memory held).
  dxf_->writeStyle(dw, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();
  dxf_->writeView(dw);
  dxf_->writeUcs(dw);
  dw.tableAppid(1);
  dxf_->writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf_->writeDimStyle(dw, 1, 1, 1, 1, 1);
  dxf_->writeBlockRecord(dw);
  dw.tableEnd();
  dw.sectionEnd();
  dw.sectionBlocks();
  for (const char* block : {"*Model_Space", "*Paper_Space", "*Paper_Space0"}) {
    dxf_->writeBlock(dw, DL_BlockData(block, 0, 0.0, 0.0, 0.0));
    dxf_->writeEndBlock(dw, block);
  }
  dw.sectionEnd();
  dw.sectionEntities();
  first_handle_ = dw.getNextHandle();
}

// Layer 0, one for the start shape's faces, one per rule; AutoCAD colours 1 to 6 in turn. Then
// one per material (two that read alike as layers are one), in the pictures' colour of it.
void DxfSink::write_layers(DL_WriterA& dw) {
  std::set<std::string> layers{"0", layer(kStartShape)};
  for (std::uint32_t r = 0; r < rule_names_.size(); ++r) layers.insert(layer(r));
  std::vector<std::uint32_t> material_layers;
  for (std::uint32_t m = 1; m < materials_.size(); ++m)
    if (layers.insert(layer(0, m)).second) material_layers.push_back(m);
  dw.tableLayers(static_cast<int>(rule_names_.size() + material_layers.size()) + 2);
  dxf_->writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
  dxf_->writeLayer(dw, DL_LayerData(layer(kStartShape), 0), DL_Attributes("", 8, 100, "CONTINUOUS", 1.0));
  for (std::uint32_t r = 0; r < rule_names_.size(); ++r)
    dxf_->writeLayer(dw, DL_LayerData(layer(r), 0),
                     DL_Attributes("", 1 + static_cast<int>(r % 6), 100, "CONTINUOUS", 1.0));
  for (std::uint32_t m : material_layers) {
    const Rgb c = material_color(m);
    const auto byte = [](float v) { return static_cast<int>(std::lround(v * 255)); };
    const int rgb = byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
    dxf_->writeLayer(dw, DL_LayerData(layer(0, m), 0),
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
  DL_WriterA& dw = *writer_;
  std::size_t at = 0;
  for (std::size_t f = 0; f < part.columns_.face_sizes.size(); ++f) {
    const std::uint32_t material = part.columns_.material.empty() ? kNoMaterial : part.columns_.material[f];
    const DL_Attributes attributes(layer(part.columns_.rule[f], material), 256, -1, "BYLAYER", 1.0);
    const auto* p = &part.columns_.positions[at];
    const std::uint32_t size = part.columns_.face_sizes[f];
    for (std::uint32_t k = 1; k + 1 < size; ++k) {
      const auto &a = p[0], &b = p[k], &c = p[k + 1];
      dxf_->write3dFace(dw, DL_3dFaceData(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], c[0], c[1], c[2], 0.0),
                        attributes);
      ++faces_;
    }
    if (outlines_)
      for (std::uint32_t k = 0; k < size; ++k) {
        const auto &a = p[k], &b = p[(k + 1) % size];
        dxf_->writeLine(dw, DL_LineData(a[0], a[1], a[2], b[0], b[1], b[2]), attributes);
        ++lines_;
      }
    at += size;
  }
  part.columns_.positions.clear();
  part.columns_.face_sizes.clear();
  part.columns_.rule.clear();
  part.columns_.material.clear();
}

void DxfSink::close() {
  DL_WriterA& dw = *writer_;
  dw.sectionEnd();
  writer_->objects_follow();
  dxf_->writeObjects(dw);
  dxf_->writeObjectsEnd(dw);
  dw.dxfEOF();
  dw.close();
  // dxflib's stream drops what it cannot write without a word (a full disk, a file size limit),
  // and writes nothing more once it failed: a file that does not end with the EOF it wrote last
  // was cut short.
  if (!ends_with(file_->temporary_path(), kDxfEnd))
    throw std::runtime_error(file_->target() + ": cannot write: the file came out short (is the disk full?)");
}

}  // namespace anygeo
