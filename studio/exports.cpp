#include "studio/exports.hpp"

#include <fmt/format.h>

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "studio/client_connection.hpp"
#include "studio/export_writer.hpp"

namespace anygeo::studio {
namespace fs = std::filesystem;
namespace {}  // namespace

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
  const ExportName name = export_name(request);
  ExportedFile out{.file = nullptr,
                   .filename = name.filename,
                   .content_type = name.content_type,
                   .command = name.command};
  auto scratch = std::make_shared<ScratchFile>(out.filename);
  if (!write_export(request, workspace, face_limit, cancel, scratch->path()))
    throw Refusal(kClientClosedRequest, "the client closed its connection");
  if (const std::optional<std::string> zipped = zipped_name(name, scratch->path())) {
    auto zip = std::make_shared<ScratchFile>(*zipped);
    zip_with_library(scratch->path(), zip->path());
    out.filename = *zipped;
    out.content_type = "application/zip";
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
