#include "studio/export_writer.hpp"

#include <fmt/format.h>

#include <cctype>
#include <filesystem>

namespace anygeo::studio {
namespace {

const char* content_type(Format format) {
  switch (format) {
    case Format::png: return "image/png";
    case Format::svg: return "image/svg+xml";
    case Format::glb: return "model/gltf-binary";
    case Format::obj: return "model/obj";
    case Format::dxf: return "image/vnd.dxf";
    case Format::stl: return "model/stl";
    case Format::threemf: return "model/3mf";
    default: return "application/octet-stream";
  }
}

}  // namespace

ExportName export_name(const RunRequest& request) {
  ExportName out;
  try {
    out.format = format_of("export." + request.format);
  } catch (const std::runtime_error& e) {
    throw Refusal(400, e.what());
  }
  if (out.format == Format::none)
    throw Refusal(400, fmt::format("format '{}': expected obj, ply, dxf, glb, svg, png, stl or 3mf", request.format));
  try {
    parse_color_by(request.color_by.value_or("size"));
  } catch (const std::exception& e) {
    throw Refusal(400, e.what());
  }
  // Named for the header and the command line alike: plain characters only.
  std::string stem = std::filesystem::path(request.path).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  const std::string kind = request.cut_sheet ? ".cut" : "";
  out.filename = is_facade_file(request.path)
                     ? fmt::format("{}{}.{}", stem, kind, request.format)
                     : fmt::format("{}.g{}{}.{}", stem, request.generation, kind, request.format);
  if (request.cut_sheet) {
    if (out.format != Format::svg && out.format != Format::dxf)
      throw Refusal(400, fmt::format("format '{}': a cut sheet is an svg or a dxf", request.format));
    if (request.solid) throw Refusal(400, "a cut sheet holds no solid: give the request one of them");
    const CutSheetSettings& c = *request.cut_sheet;
    std::string options = "--cut-sheet " + out.filename;
    if (c.frame) options += fmt::format(" --frame-width {}", *c.frame);
    if (c.units != Units::mm) options += fmt::format(" --units {}", units_name(c.units));
    if (c.scale != 1) options += fmt::format(" --scale {}", c.scale);
    if (c.width_mm != CutSheetSettings().width_mm || c.height_mm != CutSheetSettings().height_mm)
      options += fmt::format(" --sheet-size {}x{}", c.width_mm, c.height_mm);
    out.command = equivalent_command(request, options);
    out.content_type = content_type(out.format);
    return out;
  }
  const bool solid = out.format == Format::stl || out.format == Format::threemf;
  if (solid != request.solid.has_value())
    throw Refusal(400, solid ? fmt::format("format '{}' holds solids: give the request a solid, "
                                           "{{\"thickness\": T}} or {{\"base\": Z}}",
                                           request.format)
                             : fmt::format("format '{}' holds no solid: only stl and 3mf do", request.format));
  std::string options = "-o " + out.filename;
  if (request.color_by) options += " --color-by " + *request.color_by;
  if (request.solid) {
    const SolidSettings& s = *request.solid;
    options += s.base ? fmt::format(" --base {}", *s.base) : fmt::format(" --solid {}", s.thickness);
    if (s.frame) options += fmt::format(" --frame-width {}", *s.frame);
    if (s.units != Units::mm) options += fmt::format(" --units {}", units_name(s.units));
    if (s.scale != 1) options += fmt::format(" --scale {}", s.scale);
  }
  out.command = equivalent_command(request, options);
  out.content_type = content_type(out.format);
  return out;
}

bool write_export(const RunRequest& request, const Workspace& workspace, std::uint64_t face_limit,
                  const std::atomic<bool>& cancel, const std::string& path) {
  RunSettings settings;
  settings.generations = request.generation;
  settings.max_faces = face_limit;
  settings.seed = request.seed;
  settings.statistics = false;
  settings.cancel = &cancel;
  Plan plan = is_facade_file(request.path)
                  ? anygeo::plan(compiled_or_refused(compile_facade(request, workspace), request), settings)
                  : anygeo::plan(compiled_or_refused(compile_program(request, workspace), request), settings);
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;
  WriterSettings written = output_settings(plan);
  written.color_by = parse_color_by(request.color_by.value_or("size"));
  written.solid = request.solid;
  written.cut_sheet = request.cut_sheet;
  Writer writer(path, plan, std::move(written));
  if (execute(plan, {&writer.sink()}).cancelled) return false;
  writer.commit();
  return true;
}

std::optional<std::string> zipped_name(const ExportName& name, const std::string& path) {
  if (name.format != Format::obj || !std::filesystem::exists(std::filesystem::path(path).replace_extension(".mtl")))
    return std::nullopt;
  return std::filesystem::path(name.filename).replace_extension(".zip").string();
}

void zip_with_library(const std::string& path, const std::string& zip) {
  const std::filesystem::path obj(path), library = std::filesystem::path(path).replace_extension(".mtl");
  write_zip(zip, {{obj.filename().string(), obj.string()}, {library.filename().string(), library.string()}});
}

}  // namespace anygeo::studio
