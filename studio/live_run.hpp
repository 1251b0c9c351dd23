// /api/run: the editor's text compiled and run to the mesh the page draws, within the face
// budget (checked before any work), one run per channel (a newer one, by the page's sequence
// number where it gives one, cancels the older, and a client that goes cancels its own), in one of
// the RunSlots.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "studio/client_connection.hpp"
#include "studio/mesh_encoding.hpp"
#include "studio/run_request.hpp"
#include "studio/run_slots.hpp"
#include "studio/workspace.hpp"

namespace anygeo::studio {

class LiveRuns {
 public:
  // At most `waiting_limit` runs, exports and sheets wait for a slot; past it they are refused.
  LiveRuns(const Workspace& workspace, std::uint64_t face_budget, int waiting_limit);
  // The answer in the mesh format (docs/studio.md): a mesh, or a header saying why there is none.
  // Throws StudioBusy when the studio has no slot for it.
  EncodedMesh run(const RunRequest& request, ClientConnection client = ClientConnection::none());
  // Cancels every run and export in progress and every one that waits (the server is stopping).
  void cancel_all();
  // Other work that runs generations (an export, a contact sheet), in one of the same slots:
  // `work(cancel)`, whose cancel is set once the client goes or the server stops (the work then
  // throws, or the slot never came: a Refusal (kClientClosedRequest)).
  template <typename Work>
  auto in_slot(ClientConnection client, Work work) {
    const CancelFlag cancel = std::make_shared<std::atomic<bool>>(false);
    const Registered registered{*this, cancel};
    const DisconnectWatch watch(client, *cancel);
    const std::optional<RunSlots::Held> held = slots_.take(*cancel);
    if (!held) throw Refusal(kClientClosedRequest, "the client closed its connection");
    return work(std::as_const(*cancel));
  }

 private:
  using CancelFlag = std::shared_ptr<std::atomic<bool>>;
  // In-slot work, known to cancel_all while it lives.
  struct Registered {
    LiveRuns& runs;
    CancelFlag cancel;
    Registered(LiveRuns& r, CancelFlag c);
    ~Registered();
    Registered(const Registered&) = delete;
    Registered& operator=(const Registered&) = delete;
  };
  CancelFlag enter(const std::string& channel, std::uint64_t sequence);
  void leave(const std::string& channel, const CancelFlag& flag);
  const Workspace& workspace_;
  std::uint64_t face_budget_;
  std::mutex mutex_;
  struct Channel {
    CancelFlag running;          // the run in progress (or waiting), if any
    std::uint64_t sequence = 0;  // the highest number a run on it has carried
  };
  std::map<std::string, Channel> channels_;
  std::set<CancelFlag> in_slot_work_;
  std::shared_ptr<class MeshPool> meshes_;  // kept from earlier runs, for their memory
  RunSlots slots_;
};

}  // namespace anygeo::studio
