// 3MF (3D Manufacturing Format, core specification 1.3): an OPC package (a zip) of the model XML,
// its content types and the relationship that names it. The model's objects stream in the run's
// order, one per unit of work, into a scratch file beside the output; close() writes the panels
// (objects of components, which a slicer keeps together as one part) and the build, then zips.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/crc32.hpp"
#include "io/float_text.hpp"
#include "io/solid_sink.hpp"
#include "io/xml_text.hpp"
#include "io/zip_writer.hpp"

namespace anygeo {
namespace {

constexpr const char* kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
    "<Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
    "<Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>"
    "</Types>\n";
constexpr const char* kRelationships =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>\n";
// The base materials' resource id; objects are numbered after it.
constexpr std::uint32_t kMaterialsId = 1;

const char* model_unit(Units units) {
  switch (units) {
    case Units::mm: return "millimeter";
    case Units::cm: return "centimeter";
    case Units::m: return "meter";
  }
  return "millimeter";
}

std::string display_color(const Rgb& c) {
  const auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  return fmt::format("#{:02X}{:02X}{:02X}FF", byte(c.r), byte(c.g), byte(c.b));
}

class ThreemfSink final : public SolidSink {
 public:
  ThreemfSink(AtomicFile* file, const SolidInfo& info) : SolidSink(info), file_(file) {
    if (!file_) return;
    model_ = std::make_unique<AtomicFile>(*file_, ".model");
    emit(
        fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"{}\" xml:lang=\"en-US\" "
                    "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
                    "<metadata name=\"Title\">{}</metadata>\n<metadata name=\"Application\">anygeo</metadata>\n"
                    "<resources>\n<basematerials id=\"{}\">\n",
                    model_unit(info.solid.units), xml_escaped(info.mesh.comment), kMaterialsId));
    // By material where the program has materials, else by the rule that made the face (the
    // start shape's last).
    std::string bases;
    if (!info.mesh.materials.empty()) {
      for (std::size_t m = 0; m < info.mesh.materials.size(); ++m)
        bases += fmt::format("<base name=\"{}\" displaycolor=\"{}\"/>\n",
                             m == kNoMaterial ? "no material" : xml_escaped(info.mesh.materials[m]),
                             display_color(material_color(static_cast<std::uint32_t>(m))));
    } else {
      for (std::size_t r = 0; r < info.mesh.rule_names.size(); ++r)
        bases += fmt::format("<base name=\"{}\" displaycolor=\"{}\"/>\n", xml_escaped(info.mesh.rule_names[r]),
                             display_color(rule_color(static_cast<std::uint32_t>(r))));
      bases +=
          fmt::format("<base name=\"start shape\" displaycolor=\"{}\"/>\n", display_color(rule_color(kStartShape)));
    }
    emit(bases + "</basematerials>\n");
  }

  void close() override {
    refuse_without_shells(file_->target());
    // The panels in the order their first unit came, each an object of its units' objects.
    std::string tail;
    std::uint32_t id = next_id_;
    std::vector<std::uint32_t> items;
    for (const std::uint32_t root : panel_order_) {
      const std::string name = info().panels.empty()         ? info().mesh.comment
                               : root < info().panels.size() ? info().panels[root]
                                                             : fmt::format("panel {}", root + 1);
      tail += fmt::format("<object id=\"{}\" type=\"model\" name=\"{}\"><components>\n", id, xml_escaped(name));
      for (const std::uint32_t unit : panel_units_[root]) tail += fmt::format("<component objectid=\"{}\"/>\n", unit);
      tail += "</components></object>\n";
      items.push_back(id++);
    }
    tail += "</resources>\n<build>\n";
    for (const std::uint32_t item : items) tail += fmt::format("<item objectid=\"{}\"/>\n", item);
    tail += "</build>\n</model>\n";
    emit(tail);
    ZipWriter zip(*file_, kZip64From, ZipWriter::Dated::no);
    zip.add("[Content_Types].xml", kContentTypes);
    zip.add("_rels/.rels", kRelationships);
    zip.add("3D/3dmodel.model", *model_, model_crc_);
    zip.finish();
  }

 protected:
  std::unique_ptr<MeshSink> make_part() const override { return std::make_unique<ThreemfSink>(nullptr, info()); }

  void expect(std::size_t) override {}

  void begin_unit(std::uint32_t root) override {
    // A rule file's faces are one object, whatever start faces they descend from.
    units_.push_back({info().panels.empty() ? 0 : root, kNoPaint, vertices_.size(), triangles_.size()});
    unit_vertices_ = 0;
  }

  void add_shell(const Shell& shell, std::size_t face) override {
    Unit& unit = units_.back();
    const std::uint32_t paint =
        info().mesh.materials.empty()
            ? (columns_.rule[face] == kStartShape ? static_cast<std::uint32_t>(info().mesh.rule_names.size())
                                                  : columns_.rule[face])
            : columns_.material[face];
    if (unit.paint == kNoPaint) unit.paint = paint;
    char line[96];
    for (const Corner& v : shell.vertices) {
      char* out = line;
      for (int k = 0; k < 3; ++k) {
        out = std::copy_n(k == 0 ? "<vertex x=\"" : k == 1 ? "\" y=\"" : "\" z=\"", k == 0 ? 11 : 5, out);
        out = write_shortest(v[k], out);
      }
      out = std::copy_n("\"/>\n", 4, out);
      vertices_.append(line, out);
    }
    const std::string painted = paint == unit.paint ? "" : fmt::format(" p1=\"{}\"", paint);
    for (const auto& [a, b, c] : shell.triangles)
      fmt::format_to(std::back_inserter(triangles_), "<triangle v1=\"{}\" v2=\"{}\" v3=\"{}\"{}/>\n",
                     unit_vertices_ + a, unit_vertices_ + b, unit_vertices_ + c, painted);
    unit_vertices_ += shell.vertices.size();
  }

  void end_unit() override {
    Unit& unit = units_.back();
    unit.vertices_end = vertices_.size();
    unit.triangles_end = triangles_.size();
    if (unit.paint == kNoPaint) units_.pop_back();  // every face of it degenerate
  }

  void write_solids(SolidSink& sink) override {
    auto& part = static_cast<ThreemfSink&>(sink);
    for (const Unit& unit : part.units_) {
      const std::uint32_t id = next_id_++;
      if (!panel_units_.contains(unit.root)) panel_order_.push_back(unit.root);
      panel_units_[unit.root].push_back(id);
      emit(fmt::format("<object id=\"{}\" type=\"model\" pid=\"{}\" pindex=\"{}\"><mesh><vertices>\n", id, kMaterialsId,
                       unit.paint));
      emit(std::string_view(part.vertices_).substr(unit.vertices_start, unit.vertices_end - unit.vertices_start));
      emit("</vertices><triangles>\n");
      emit(std::string_view(part.triangles_).substr(unit.triangles_start, unit.triangles_end - unit.triangles_start));
      emit("</triangles></mesh></object>\n");
    }
    part.units_.clear();
    part.vertices_.clear();
    part.triangles_.clear();
  }

 private:
  static constexpr std::uint32_t kNoPaint = 0xFFFFFFFF;
  struct Unit {
    std::uint32_t root, paint;  // paint: the base material of its first shell, the object's
    std::size_t vertices_start, triangles_start, vertices_end = 0, triangles_end = 0;
  };
  void emit(std::string_view bytes) {
    model_crc_ = crc32(model_crc_, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
    model_->write(bytes);
  }
  AtomicFile* file_;
  std::unique_ptr<AtomicFile> model_;  // the scratch file the model streams into
  std::uint32_t model_crc_ = 0;
  std::uint32_t next_id_ = kMaterialsId + 1;
  std::vector<std::uint32_t> panel_order_;
  std::map<std::uint32_t, std::vector<std::uint32_t>> panel_units_;  // by root: its units' object ids
  // A part's encoded units: each one's vertices and triangles, which its object holds apart.
  std::vector<Unit> units_;
  std::string vertices_, triangles_;
  std::size_t unit_vertices_ = 0;
};

}  // namespace

std::unique_ptr<SolidSink> make_threemf_sink(AtomicFile& file, const SolidInfo& info) {
  return std::make_unique<ThreemfSink>(&file, info);
}

}  // namespace anygeo
