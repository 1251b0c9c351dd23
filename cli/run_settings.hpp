// The command line's options as the library's settings, and its one face-limit guard.
#pragma once

#include <functional>
#include <string>

#include "api/anygeo.hpp"
#include "cli/options.hpp"

namespace anygeo::cli {

// The run the options ask for (start mesh, read here, frame, threads), without a face limit.
RunSettings run_settings(const Options& o);
// The options over `defaults`: a plan's output_settings, or a contact sheet's title.
WriterSettings writer_settings(const Options& o, WriterSettings defaults);
// --cut-sheet's: the output's, as a cut sheet.
WriterSettings cut_sheet_settings(const Options& o, WriterSettings defaults);

// Runs `attempt`; when it hits the face limit, says so ("generation 10 has 37,775,104 faces, more
// than --max-faces 10000000 (about 3.1 GB); raise it to write it") and returns false.
bool within_face_limit(const Options& o, const std::string& purpose, const std::function<void()>& attempt,
                       const std::string& detail = {});
// The same of a plan's verdict.
bool within_face_limit(const Options& o, const std::string& purpose, const Plan& plan, const std::string& detail = {});

}  // namespace anygeo::cli
