// An export's file: the one the equivalent anygeo-run command writes, named and written alike for
// the studio's /api/export (which sends it from a scratch folder, an OBJ and its .mtl zipped) and
// the playground's worker (which hands the page its bytes).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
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

// An OBJ with materials names its .mtl beside it, which goes with it in one download: the name of
// the zip of both ("x.g5.zip"), or nothing for any other export.
std::optional<std::string> zipped_name(const ExportName& name, const std::string& path);
// Zips the OBJ at `path` and its .mtl into `zip`, each by its own name.
void zip_with_library(const std::string& path, const std::string& zip);

}  // namespace anygeo::studio
