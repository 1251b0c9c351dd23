// The writers behind one interface: a mesh file (OBJ, PLY) or DXF streamed as the faces come, or
// a scene held whole for pictures (PNG, SVG) and glTF; and contact sheets of several generations.
#include <fmt/format.h>

#include <cctype>
#include <limits>

#include "api/plan_state.hpp"
#include "io/atomic_file.hpp"
#include "io/colors.hpp"
#include "io/cut_sheet.hpp"
#if ANYGEO_SYSTEM_WRITERS
#include "io/dxf_sink.hpp"
#include "io/picture.hpp"
#endif
#include "io/gltf_writer.hpp"
#include "io/material_library.hpp"
#include "io/mesh_sink.hpp"
#include "io/part_manifest.hpp"
#include "io/projection.hpp"
#include "io/scene.hpp"
#include "io/solid_sink.hpp"
#include "io/svg_writer.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

static std::string file_name_of(const std::string& path) { return path.substr(path.rfind('/') + 1); }

struct Writer::State {
  State(const std::string& target, std::vector<std::string> names, WriterSettings wanted)
      : path(target),
        format(format_of(target)),
        rule_names(std::move(names)),
        file(target, wanted.synced),
        settings(std::move(wanted)) {}
  std::string path;
  Format format;
  std::vector<std::string> rule_names;
  AtomicFile file;  // before the settings, which are moved in after it is opened as they say
  WriterSettings settings;
  std::unique_ptr<AtomicFile> library;  // an OBJ's materials, beside it
  std::unique_ptr<MeshSink> mesh;
  SolidSink* solid = nullptr;  // the mesh, where it is an STL's or a 3MF's
#if ANYGEO_SYSTEM_WRITERS
  std::unique_ptr<DxfSink> dxf;
#endif
  std::unique_ptr<SceneSink> scene;
  std::vector<std::string> sheet_labels;    // a cut sheet's, by panel
  std::optional<CutSheetReport> cut_sheet;  // once written
  Sink* sink = nullptr;
};

Writer::Writer(const std::string& path, std::vector<std::string> rule_names, int generation, WriterSettings settings)
    : Writer(path, std::move(rule_names), generation, std::move(settings), {},
             {fmt::format("generation {}", generation)}) {}

Writer::Writer(const std::string& path, std::vector<std::string> rule_names, int generation, WriterSettings settings,
               std::vector<std::string> panels, std::vector<std::string> labels)
    : state_(new State(path, std::move(rule_names), std::move(settings))) {
  State& s = *state_;
  if (s.settings.cut_sheet) {
    if (s.format != Format::svg && s.format != Format::dxf)
      throw std::runtime_error(path + ": a cut sheet is an .svg or a .dxf");
    if (const std::string problem = cut_sheet_settings_problem(*s.settings.cut_sheet); !problem.empty())
      throw std::runtime_error(path + ": " + problem);
    s.sheet_labels = std::move(labels);
    s.scene = std::make_unique<SceneSink>(generation, false, false, s.settings.predicted);
    s.sink = &s.scene->sink();
  } else if (s.format == Format::stl || s.format == Format::threemf) {
    if (!s.settings.solid)
      throw std::runtime_error(
          fmt::format("{}: {} holds solids: give them a thickness (--solid T, or a base plane, --base Z)", path,
                      s.format == Format::stl ? "an STL" : "a 3MF"));
    if (const std::string problem = solid_settings_problem(*s.settings.solid); !problem.empty())
      throw std::runtime_error(path + ": " + problem);
    SolidInfo info{MeshInfo{generation, Weld::none, s.settings.comment, s.rule_names, std::nullopt,
                            s.settings.materials},
                   *s.settings.solid, std::move(panels)};
    std::unique_ptr<SolidSink> solid =
        s.format == Format::stl ? make_stl_sink(s.file, info) : make_threemf_sink(s.file, info);
    s.solid = solid.get();
    s.mesh = std::move(solid);
    s.sink = s.mesh.get();
  } else if (s.format == Format::obj || s.format == Format::ply) {
    MeshInfo info{generation,   s.settings.weld,      s.settings.comment,
                  s.rule_names, s.settings.predicted, s.settings.materials};
    s.mesh = s.format == Format::obj ? make_obj_sink(s.file, info) : make_ply_sink(s.file, info);
    if (s.format == Format::obj && !info.materials.empty()) {
      s.library = std::make_unique<AtomicFile>(material_library_path(path), s.settings.synced);
      s.library->write(material_library(info.materials, s.settings.comment));
    }
    s.sink = s.mesh.get();
#if ANYGEO_SYSTEM_WRITERS
  } else if (s.format == Format::dxf) {
    s.dxf = std::make_unique<DxfSink>(s.file, s.rule_names, s.settings.materials, generation, s.settings.outlines);
    s.sink = s.dxf.get();
#endif
  } else {
    s.scene = std::make_unique<SceneSink>(generation, needs_measures(s.settings.color_by),
                                          !s.settings.materials.empty(), s.settings.predicted);
    s.sink = &s.scene->sink();
  }
}

// A facade's panels by their rule file's name alone: the facade names them by their whole path.
static std::vector<std::string> panel_names(const Plan& plan) {
  std::vector<std::string> panels;
  for (std::size_t i = 0; i < plan.panels().size(); ++i)
    panels.push_back(fmt::format("panel {}: {}", i + 1, file_name_of(plan.panels()[i].file)));
  return panels;
}

// What a cut sheet writes under each panel: the panel and the file it is of.
static std::vector<std::string> sheet_labels(const Plan& plan) {
  std::vector<std::string> labels;
  for (const std::string& panel : panel_names(plan))
    labels.push_back(fmt::format("{}, {}", file_name_of(plan.name()), panel));
  if (labels.empty()) labels.push_back(fmt::format("{}, generation {}", plan.name(), plan.generation()));
  return labels;
}

Writer::Writer(const std::string& path, const Plan& plan, WriterSettings settings)
    : Writer(
          path, plan.rule_names(), plan.generation(),
          [&] {
            settings.predicted = plan.mesh();
            settings.materials = plan.material_names();
            return std::move(settings);
          }(),
          panel_names(plan), sheet_labels(plan)) {}

WriterSettings output_settings(const Plan& plan) {
  WriterSettings w;
  if (plan.is_facade()) {
    w.picture.title = plan.title();
  } else {
    w.picture.title = fmt::format("{}, generation {}", plan.name(), plan.generation());
    w.picture.count_in_title = true;
  }
  w.comment = fmt::format("anygeo {} generation {}", plan.name(), plan.generation());
  return w;
}

Writer::~Writer() = default;

Sink& Writer::sink() { return *state_->sink; }

void Writer::commit() {
  State& s = *state_;
  if (s.mesh) s.mesh->close();
#if ANYGEO_SYSTEM_WRITERS
  if (s.dxf) s.dxf->close();
#endif
  if (s.scene && s.settings.cut_sheet) {
    const CutSheet sheet = lay_out_cut_sheet(s.scene->scene(), s.sheet_labels, *s.settings.cut_sheet);
#if ANYGEO_SYSTEM_WRITERS
    if (s.format == Format::dxf) write_cut_sheet_dxf(sheet, s.file);
#endif
    if (s.format == Format::svg) write_cut_sheet_svg(sheet, s.settings.picture.title, s.file);
    s.cut_sheet = sheet.report;
  } else if (s.scene) {
    const Scene& scene = s.scene->scene();
    const Coloring coloring(s.settings.color_by, scene, s.rule_names, s.settings.materials);
#if ANYGEO_SYSTEM_WRITERS
    if (s.format == Format::png) write_png(scene, coloring, s.settings.view, s.settings.picture, s.file);
#endif
    if (s.format == Format::svg) write_svg(scene, coloring, s.settings.picture, s.file);
    if (s.format == Format::glb) write_glb(scene, coloring, s.rule_names, s.settings.materials, s.file);
  }
  // The library first: an OBJ is never there without the materials it names.
  if (s.library) s.library->commit();
  s.file.commit();
}

std::string Writer::summary() const {
  const State& s = *state_;
  if (s.cut_sheet) {
    const CutSheetReport& r = *s.cut_sheet;
    const CutSheetSettings& c = *s.settings.cut_sheet;
    std::string turned;
    if (r.turned) turned = fmt::format(" ({} turned a quarter to fit)", r.turned);
    return fmt::format(
        "wrote {}: {} panel{} on {} sheet{} of {:g} x {:g} mm{}, cut paths: {} outlines, {} holes, {} openings", s.path,
        r.panels, r.panels == 1 ? "" : "s", r.sheets, r.sheets == 1 ? "" : "s", c.width_mm, c.height_mm, turned,
        r.outlines, r.holes, r.openings);
  }
  if (s.solid) return solid_summary(s.path, s.solid->report(), *s.settings.solid);
  if (s.mesh)
    return fmt::format("wrote {}: {} faces, {} vertices", s.path, s.mesh->face_count(), s.mesh->vertex_count());
#if ANYGEO_SYSTEM_WRITERS
  if (s.dxf)
    return fmt::format("wrote {}: {} 3DFACE and {} LINE entities", s.path, s.dxf->face_entities(),
                       s.dxf->line_entities());
#endif
  return fmt::format("wrote {}: {} faces", s.path, s.scene->scene().face_count());
}

std::optional<SolidReport> Writer::solid_report() const {
  if (!state_->solid) return std::nullopt;
  return state_->solid->report();
}

std::optional<CutSheetReport> Writer::cut_sheet_report() const { return state_->cut_sheet; }

void Writer::describe(PartManifest& manifest) const {
  const State& s = *state_;
  manifest.format = format_name(s.format);
  for (char& c : manifest.format) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  manifest.comment = s.settings.comment;
  manifest.weld = s.settings.weld;
  manifest.outlines = s.settings.outlines;
  manifest.rule_names = s.rule_names;
  manifest.materials = s.settings.materials;
  if (s.mesh) {
    manifest.vertices = s.mesh->vertex_count();
    manifest.faces = s.mesh->face_count();
  }
  if (s.solid) {
    manifest.solid = s.settings.solid;
    manifest.solid_report = s.solid->report();
    manifest.unit_volumes = s.solid->unit_volumes();
  }
#if ANYGEO_SYSTEM_WRITERS
  if (s.dxf) {
    manifest.faces = s.dxf->face_entities();
    manifest.lines = s.dxf->line_entities();
    manifest.first_handle = s.dxf->first_entity_handle();
  }
#endif
}

// Without the system writers format_of refuses the .png, and nothing is left to do.
void write_contact_sheet([[maybe_unused]] std::vector<Plan>& plans,
                         [[maybe_unused]] const std::vector<std::string>& labels, const std::string& path,
                         [[maybe_unused]] const WriterSettings& writer) {
  if (format_of(path) != Format::png) throw std::runtime_error("a contact sheet is a PNG: " + path);
#if ANYGEO_SYSTEM_WRITERS
  for (const Plan& p : plans)
    if (const FaceLimitError* refused = p.refusal()) throw *refused;
  AtomicFile file(path);
  std::vector<std::unique_ptr<SceneSink>> scenes;
  std::vector<std::unique_ptr<Coloring>> colorings;
  std::vector<SheetTile> tiles;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    Plan& p = plans[i];
    scenes.push_back(std::make_unique<SceneSink>(p.generation(), needs_measures(writer.color_by),
                                                 !p.material_names().empty(), p.mesh()));
    execute(p, {&scenes.back()->sink()});
    colorings.push_back(
        std::make_unique<Coloring>(writer.color_by, scenes.back()->scene(), p.rule_names(), p.material_names()));
    tiles.push_back({&scenes.back()->scene(), colorings.back().get(), i < labels.size() ? labels[i] : std::string()});
  }
  write_contact_sheet(tiles, writer.view, writer.picture, file);
  file.commit();
#endif
}

void write_contact_sheet(const Program& program, const RunSettings& settings, int first, int last,
                         const std::string& path, const WriterSettings& writer) {
  std::vector<Plan> plans;
  for (int g = first; g <= last; ++g) {
    RunSettings one = settings;
    one.generations = g;
    plans.push_back(plan(program, std::move(one)));
  }
  write_contact_sheet(plans, {}, path, writer);
}

}  // namespace anygeo
