// The studio's routes (docs/studio.md), one a file, each made with what it reads and changes;
// StudioServer wires them to their paths.
#pragma once

#include <httplib.h>

#include <cstdint>

#include "studio/live_run.hpp"
#include "studio/routes/file_changes.hpp"
#include "studio/server.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

using Route = httplib::Server::Handler;

// GET /api/workspace: the served folder's rule and facade files, and the budgets the page runs within.
Route workspace_route(const Workspace& workspace, const ServerOptions& options);
// GET /api/file: a file's text and version.
Route read_file_route(const Workspace& workspace);
// PUT /api/file: saves the editor's text, unless the file changed on disk since the version it had.
Route save_file_route(Workspace& workspace, FileChanges& changes);
// GET /api/watch: the file once its version is no longer the one the page has, or 204 after a while.
Route watch_route(const Workspace& workspace, FileChanges& changes);
// POST /api/run: the mesh of a live run, in the mesh format.
Route run_route(const Workspace& workspace, LiveRuns& runs);
// POST /api/export: the file the equivalent anygeo-run command writes, as a download.
Route export_route(const Workspace& workspace, LiveRuns& runs, std::uint64_t export_limit);
// GET /api/sheet: a rule file's contact sheet, a PNG.
Route sheet_route(const Workspace& workspace, LiveRuns& runs, std::uint64_t face_budget);
// Everything else: the embedded page's files.
Route page_route();

}  // namespace anygeo::studio
