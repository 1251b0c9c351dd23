#include "cli/output.hpp"

#include <fmt/format.h>

#include "io/colors.hpp"
#include "io/gltf_writer.hpp"
#include "io/picture.hpp"
#include "io/svg_writer.hpp"

namespace anygeo::cli {

Output::Output(const Options& o, Format format, const Subdivision& rules, int generation, std::string title)
    : options_(o), format_(format), rules_(rules), title_(std::move(title)) {
  if (format == Format::none) return;
  file_ = std::make_unique<AtomicFile>(o.output);
  if (format == Format::obj || format == Format::ply) {
    MeshInfo info{generation, o.weld, fmt::format("anygeo {} generation {}", o.rule_file, generation), {}};
    for (const RuleProgram& r : rules.rules) info.rule_names.push_back(r.name);
    mesh_ = format == Format::obj ? make_obj_sink(*file_, info) : make_ply_sink(*file_, info);
    sink_ = mesh_.get();
  } else if (format == Format::dxf) {
    dxf_ = std::make_unique<DxfSink>(*file_, rules, generation, o.outlines);
    sink_ = dxf_.get();
  } else {
    scene_ = std::make_unique<SceneSink>(generation, needs_measures(parse_color_by(o.color_by)));
    sink_ = scene_.get();
  }
}

void Output::commit() {
  if (mesh_) mesh_->close();
  if (dxf_) dxf_->close();
  if (scene_) {
    const Scene& scene = scene_->scene();
    const Coloring coloring(parse_color_by(options_.color_by), scene, rules_);
    PictureStyle style = options_.picture;
    style.title = title_;
    if (format_ == Format::png) write_png(scene, coloring, options_.view, style, *file_);
    if (format_ == Format::svg) write_svg(scene, coloring, style, *file_);
    if (format_ == Format::glb) write_glb(scene, coloring, rules_, *file_);
  }
  if (file_) file_->commit();
}

void Output::report() const {
  if (mesh_) fmt::print("wrote {}: {} faces, {} vertices\n", options_.output, mesh_->face_count(), mesh_->vertex_count());
  if (dxf_) fmt::print("wrote {}: {} 3DFACE and {} LINE entities\n", options_.output, dxf_->face_entities(), dxf_->line_entities());
  if (scene_) fmt::print("wrote {}: {} faces\n", options_.output, scene_->scene().face_count());
}

}  // namespace anygeo::cli
