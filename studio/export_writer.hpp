// An export's file: the one the equivalent anygeo-run command writes, named and written alike for
// the studio's /api/export (which sends it from a scratch folder, an OBJ and its .mtl zipped) and
// the playground's worker (which hands the page its bytes).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "studio/run_request.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

struct ExportName {
  Format format = Format::none;
  std::string filename;  // "q12_t9_p2_o10.g5.dxf"
  std::string content_type;
  std::string command;  // "anygeo-run q12_t9_p2_o10.rules -g 5 -o q12_t9_p2_o10.g5.dxf"
};

// Throws Refusal (400) for a format or a colour mode it does not know.
ExportName export_name(const RunRequest& request);

// Writes the export to `path` (an OBJ with materials: its .mtl beside it); false where `cancel`
// stopped it, leaving no file. Throws Refusal (400) for text that does not compile (the message is
// the diagnostics as printed) and FaceLimitError past `face_limit`.
bool write_export(const RunRequest& request, const Workspace& workspace, std::uint64_t face_limit,
                  const std::atomic<bool>& cancel, const std::string& path);

}  // namespace anygeo::studio
