// /api/run: the editor's text compiled and run to the mesh the page draws, within the face
// budget (checked before any work), one run per channel (a newer one, by the page's sequence
// number where it gives one, cancels the older), and at most two at once (each uses every core; a
// third would only wait for them).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <semaphore>
#include <string>
#include <vector>

#include "studio/mesh_encoding.hpp"
#include "studio/run_request.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

class LiveRuns {
 public:
  LiveRuns(const Workspace& workspace, std::uint64_t face_budget);
  // The answer in the mesh format (docs/studio.md): a mesh, or a header saying why there is none.
  EncodedMesh run(const RunRequest& request);
  // Cancels every run in progress and every one that waits (the server is stopping).
  void cancel_all();
  // Other work that runs generations (an export, a contact sheet), in one of the same two slots.
  template <typename Work>
  auto in_slot(Work work) {
    slots_.acquire();
    const SlotHeld held{slots_};
    return work();
  }

 private:
  struct SlotHeld {
    std::counting_semaphore<2>& slots;
    ~SlotHeld() { slots.release(); }
  };
  using CancelFlag = std::shared_ptr<std::atomic<bool>>;
  CancelFlag enter(const std::string& channel, std::uint64_t sequence);
  void leave(const std::string& channel, const CancelFlag& flag);
  // What the header says of a run once it is made, besides its mesh.
  using Describe = std::function<void(Json&, const StudioMesh&, const RunReport&)>;
  EncodedMesh mesh_answer(Json& header, const std::atomic<bool>& cancel, Plan& plan, const Describe& describe);
  RunSettings live_settings(const RunRequest& request, const std::atomic<bool>& cancel) const;
  EncodedMesh run_program(const RunRequest& request, Json& header, const std::atomic<bool>& cancel);
  EncodedMesh run_facade(const RunRequest& request, Json& header, const std::atomic<bool>& cancel);

  const Workspace& workspace_;
  std::uint64_t face_budget_;
  std::mutex mutex_;
  struct Channel {
    CancelFlag running;          // the run in progress (or waiting), if any
    std::uint64_t sequence = 0;  // the highest number a run on it has carried
  };
  std::map<std::string, Channel> channels_;
  std::shared_ptr<class MeshPool> meshes_;  // kept from earlier runs, for their memory
  std::counting_semaphore<2> slots_{2};
};

}  // namespace anygeo::studio
