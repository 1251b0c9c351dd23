#include "studio/exports.hpp"

#include <fmt/format.h>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studio/client_connection.hpp"

namespace anygeo::studio {
namespace fs = std::filesystem;
namespace {

const char* content_type(Format format) {
  switch (format) {
    case Format::png: return "image/png";
    case Format::svg: return "image/svg+xml";
    case Format::glb: return "model/gltf-binary";
    case Format::obj: return "model/obj";
    case Format::dxf: return "image/vnd.dxf";
    default: return "application/octet-stream";
  }
}

template <typename T>
const T& compiled_or_refused(const Compilation<T>& compiled, const RunRequest& request) {
  if (!compiled.value) throw Refusal(400, printed_diagnostics(compiled, request.path));
  return *compiled.value;
}

}  // namespace

void remove_stale_scratch_folders() {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path(error), error)) {
    const std::string name = entry.path().filename().string();
    unsigned long pid = 0;
    unsigned number = 0;
    char end = 0;
    if (std::sscanf(name.c_str(), "anygeo-studio-%lu-%u%c", &pid, &number, &end) != 2 || !entry.is_directory(error))
      continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // running, or not ours to ask
    if (fs::remove_all(entry.path(), error) != static_cast<std::uintmax_t>(-1))
      fmt::print(stderr, "anygeo-studio: removed {}, left by process {}, which is gone\n", entry.path().string(), pid);
  }
}

ScratchFile::ScratchFile(const std::string& name) {
  static std::atomic<unsigned> next{0};
  folder_ = (fs::temp_directory_path() / fmt::format("anygeo-studio-{}-{}", ::getpid(), next++)).string();
  fs::create_directories(folder_);
  path_ = (fs::path(folder_) / name).string();
}

ScratchFile::~ScratchFile() {
  std::error_code ignored;
  fs::remove_all(folder_, ignored);
}

std::uint64_t ScratchFile::size() const { return fs::file_size(path_); }

std::string ScratchFile::bytes() const {
  std::ifstream in(path_, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return std::move(out).str();
}

ExportedFile export_file(const RunRequest& request, const Workspace& workspace, std::uint64_t face_limit,
                         const std::atomic<bool>& cancel) {
  Format format = Format::none;
  try {
    format = format_of("export." + request.format);
  } catch (const std::runtime_error& e) {
    throw Refusal(400, e.what());
  }
  if (format == Format::none)
    throw Refusal(400, fmt::format("format '{}': expected obj, ply, dxf, glb, svg or png", request.format));
  const std::string color_by = request.color_by.value_or("size");
  try {
    parse_color_by(color_by);
  } catch (const std::exception& e) {
    throw Refusal(400, e.what());
  }
  const bool facade = is_facade_file(request.path);
  RunSettings settings;
  settings.generations = request.generation;
  settings.max_faces = face_limit;
  settings.seed = request.seed;
  settings.statistics = false;
  settings.cancel = &cancel;
  // Named for the header and the command line alike: plain characters only.
  std::string stem = fs::path(request.path).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  ExportedFile out;
  out.filename = facade ? fmt::format("{}.{}", stem, request.format)
                        : fmt::format("{}.g{}.{}", stem, request.generation, request.format);
  std::string options = "-o " + out.filename;
  if (request.color_by) options += " --color-by " + *request.color_by;
  out.command = equivalent_command(request, options);
  out.content_type = content_type(format);
  auto scratch = std::make_shared<ScratchFile>(out.filename);
  const ScratchFile& file = *scratch;
  Plan plan = facade ? anygeo::plan(compiled_or_refused(compile_facade(request, workspace), request), settings)
                     : anygeo::plan(compiled_or_refused(compile_program(request, workspace), request), settings);
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;
  WriterSettings written = output_settings(plan);
  written.color_by = parse_color_by(color_by);
  Writer writer(file.path(), plan, std::move(written));
  if (execute(plan, {&writer.sink()}).cancelled)
    throw Refusal(kClientClosedRequest, "the client closed its connection");
  writer.commit();
  // An OBJ with materials names its .mtl beside it: both go in one zip, one download.
  const fs::path library = fs::path(file.path()).replace_extension(".mtl");
  if (format == Format::obj && fs::exists(library)) {
    const std::string obj = out.filename;
    out.filename = fs::path(obj).replace_extension(".zip").string();
    out.content_type = "application/zip";
    auto zip = std::make_shared<ScratchFile>(out.filename);
    write_zip(zip->path(), {{obj, file.path()}, {library.filename().string(), library.string()}});
    scratch = std::move(zip);
  }
  out.file = std::move(scratch);
  return out;
}

std::string contact_sheet(const std::string& path, const Workspace& workspace, int first, int last,
                          std::uint64_t face_budget) {
  RunRequest request;
  request.path = path;
  request.text = workspace.read(path).text;
  const Compilation<Program> compiled = compile_program(request, workspace);
  const Program& program = compiled_or_refused(compiled, request);
  RunSettings settings;
  settings.max_faces = face_budget;
  ScratchFile file("sheet.png");
  WriterSettings sheet;
  sheet.picture.title = fmt::format("{}: generations {} to {}", path, first, last);
  write_contact_sheet(program, settings, first, last, file.path(), sheet);
  return file.bytes();
}

}  // namespace anygeo::studio
