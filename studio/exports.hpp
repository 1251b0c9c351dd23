// /api/export: the editor's text run into the command line's Writer for a format, in a temporary
// file read back whole, with the anygeo-run command that writes the same file.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "studio/run_request.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

// A file of this process's own in the temporary folder, removed when its last owner lets go: an
// export is sent from it as the client reads, not held in memory.
class ScratchFile {
 public:
  // `name` in a folder of its own (an OBJ's .mtl is written beside it, and goes with it).
  explicit ScratchFile(const std::string& name);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }
  std::uint64_t size() const;
  std::string bytes() const;

 private:
  std::string folder_, path_;
};

// Removes the scratch folders that studios no longer running left in the temporary folder (one
// killed, or stopped by a signal in the middle of sending an export), saying so on stderr.
void remove_stale_scratch_folders();

struct ExportedFile {
  std::shared_ptr<const ScratchFile> file;
  std::string filename;  // "q12_t9_p2_o10.g5.dxf"; an OBJ with materials is a zip of it and its .mtl
  std::string content_type;
  std::string command;  // "anygeo-run q12_t9_p2_o10.rules -g 5 -o q12_t9_p2_o10.g5.dxf"
};

// Throws Refusal (400) for a format it does not know or text that does not compile (the message
// is the diagnostics as printed), FaceLimitError past `face_limit` (the server's export limit, not
// its live face budget: a generation too large to draw can still be exported), and Refusal
// (kClientClosedRequest) once `cancel` is set, leaving no file.
ExportedFile export_file(const RunRequest& request, const Workspace& workspace, std::uint64_t face_limit,
                         const std::atomic<bool>& cancel);

// A PNG contact sheet of generations first..last of the file at `path` as it is on disk.
std::string contact_sheet(const std::string& path, const Workspace& workspace, int first, int last,
                          std::uint64_t face_budget);

}  // namespace anygeo::studio
