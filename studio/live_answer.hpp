// The answer to one live run, made without a server around it: the editor's text compiled as the
// file at its path (imports from the workspace), run within the face budget to the mesh the page
// draws, with the header that says what it is (docs/studio.md, "The mesh format"). The studio's
// /api/run and the playground's worker both answer with it, so the page reads the same bytes.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "studio/mesh_encoding.hpp"
#include "studio/run_request.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

// Where a run's faces go, and when it may start: `mesh` gives the memory to fill (kept from an
// earlier run, where there is one), `in_slot` runs the run when it may (the server's slots) and
// returns false when it never came (a newer run replaced it). Asked only once the text compiled
// and the run is within the budget.
struct LiveRunPlace {
  std::function<std::shared_ptr<StudioMesh>()> mesh = [] { return std::make_shared<StudioMesh>(); };
  std::function<bool(const std::function<void()>& run)> in_slot = [](const std::function<void()>& run) {
    run();
    return true;
  };
};

// A mesh, or a header saying why there is none: errors, over the budget, cancelled (`cancel` set
// before or while it ran), or an error of the run (a generation past the last that runs).
EncodedMesh live_answer(const RunRequest& request, const Workspace& workspace, std::uint64_t face_budget,
                        const std::atomic<bool>& cancel, const LiveRunPlace& place = {});

}  // namespace anygeo::studio
