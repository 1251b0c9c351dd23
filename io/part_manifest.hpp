// What a part of a run split across machines (`anygeo-run --part K/N`) says of itself: written
// beside its file as FILE.part, and into its `--stats --format json` document as "part". It holds
// what a merge needs to join the parts into the whole run's file and statistics, exactly, and to
// refuse parts that are not of one run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "io/json.hpp"

namespace anygeo {

// As one JSON object; floats as their bits, so that they read back exactly.
Json manifest_json(const PartManifest& manifest);
// The settings solids were made with, as a manifest holds them: parts merge only where they agree.
Json solid_settings_json(const SolidSettings& solid);
std::string manifest_text(const PartManifest& manifest);  // its one-line text, as FILE.part holds it
// Throws std::runtime_error naming `name` for a value or text that is no manifest.
PartManifest manifest_of(const Json& value, const std::string& name);
PartManifest parse_manifest(const std::string& text, const std::string& name);
// The manifest of a part: FILE.part beside a part's file, or the "part" member of a part's
// `--stats --format json` document (a .json). Throws std::runtime_error naming what is missing.
PartManifest read_manifest(const std::string& part);

}  // namespace anygeo
