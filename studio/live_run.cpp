#include "studio/live_run.hpp"

#include "studio/live_answer.hpp"

namespace anygeo::studio {
// Meshes that go back when the last answer that points into them is sent. Two are kept, one per
// run that may go at once; fresh pages are slow to touch (each a page fault), kept ones are not.
class MeshPool : public std::enable_shared_from_this<MeshPool> {
 public:
  std::shared_ptr<StudioMesh> take() {
    std::unique_ptr<StudioMesh> mesh;
    {
      std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        mesh = std::move(free_.back());
        free_.pop_back();
      }
    }
    if (!mesh) mesh = std::make_unique<StudioMesh>();
    return std::shared_ptr<StudioMesh>(mesh.release(), [pool = weak_from_this()](StudioMesh* m) {
      std::unique_ptr<StudioMesh> returned(m);
      if (const auto p = pool.lock()) p->keep(std::move(returned));
    });
  }

 private:
  void keep(std::unique_ptr<StudioMesh> mesh) {
    std::lock_guard lock(mutex_);
    if (free_.size() < 2) free_.push_back(std::move(mesh));
  }
  std::mutex mutex_;
  std::vector<std::unique_ptr<StudioMesh>> free_;
};

LiveRuns::LiveRuns(const Workspace& workspace, std::uint64_t face_budget, int waiting_limit)
    : workspace_(workspace), face_budget_(face_budget), meshes_(std::make_shared<MeshPool>()), slots_(waiting_limit) {}

LiveRuns::CancelFlag LiveRuns::enter(const std::string& channel, std::uint64_t sequence) {
  auto flag = std::make_shared<std::atomic<bool>>(false);
  if (channel.empty()) return flag;  // a run of no channel replaces none
  std::lock_guard lock(mutex_);
  Channel& current = channels_[channel];
  // A tab's requests travel on connections of their own and may arrive out of order: the number
  // the page gave each decides which is newer. One older than the latest is cancelled before it
  // starts, even where the latest has already been answered.
  if (sequence != 0 && sequence < current.sequence) {
    flag->store(true);
    return flag;
  }
  if (current.running) current.running->store(true);
  current.running = flag;
  current.sequence = std::max(current.sequence, sequence);
  return flag;
}

void LiveRuns::leave(const std::string& channel, const CancelFlag& flag) {
  std::lock_guard lock(mutex_);
  const auto it = channels_.find(channel);
  if (it == channels_.end() || it->second.running != flag) return;
  // The latest number stays, to refuse a late older request: a tab that numbers its runs keeps
  // its entry.
  if (it->second.sequence == 0)
    channels_.erase(it);
  else
    it->second.running = nullptr;
}

void LiveRuns::cancel_all() {
  std::lock_guard lock(mutex_);
  for (auto& [name, channel] : channels_)
    if (channel.running) channel.running->store(true);
  for (const CancelFlag& work : in_slot_work_) work->store(true);
}

LiveRuns::Registered::Registered(LiveRuns& r, CancelFlag c) : runs(r), cancel(std::move(c)) {
  std::lock_guard lock(runs.mutex_);
  runs.in_slot_work_.insert(cancel);
}

LiveRuns::Registered::~Registered() {
  std::lock_guard lock(runs.mutex_);
  runs.in_slot_work_.erase(cancel);
}

EncodedMesh LiveRuns::run(const RunRequest& request, ClientConnection client) {
  const CancelFlag cancel = enter(request.channel, request.sequence);
  struct Leaving {
    LiveRuns& runs;
    const RunRequest& request;
    const CancelFlag& cancel;
    ~Leaving() { runs.leave(request.channel, cancel); }
  } const leaving{*this, request, cancel};
  const DisconnectWatch watch(client, *cancel);
  const LiveRunPlace place{.mesh = [this] { return meshes_->take(); },
                           .in_slot =
                               [this, &cancel](const std::function<void()>& work) {
                                 const std::optional<RunSlots::Held> held = slots_.take(*cancel);
                                 if (held) work();
                                 return held.has_value();
                               }};
  return live_answer(request, workspace_, face_budget_, *cancel, place);
}

}  // namespace anygeo::studio
