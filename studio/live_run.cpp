#include "studio/live_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "api/documents.hpp"

namespace anygeo::studio {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point begin) { return std::chrono::duration<double>(Clock::now() - begin).count(); }

RunSummary run_summary(int generation, double seconds) {
  RunSummary summary;
  summary.generation = generation;
  summary.seconds = seconds;
  summary.peak_memory_mb = peak_memory_mb();
  return summary;
}

Json counts_by_size(const std::array<Count, kMaxFaceSize + 1>& by_size) {
  Json out = Json::object();
  for (int size = 0; size <= kMaxFaceSize; ++size)
    if (by_size[size]) out[std::to_string(size)] = to_string(by_size[size]);
  return out;
}

// Generations first..last (as far as `all` goes), counts as decimal strings: they pass 2^53.
Json predictions(const std::vector<PredictedCounts>& all, std::size_t first) {
  Json out = Json::array();
  for (std::size_t g = first; g < all.size(); ++g) {
    if (all[g].overflow) break;
    out.push_back({{"generation", g}, {"faces", to_string(all[g].faces)}, {"by_size", counts_by_size(all[g].by_size)}});
  }
  return out;
}

template <typename T>
bool compiled_into(const Compilation<T>& compiled, const RunRequest& request, Json& header) {
  header["ok"] = compiled.value.has_value();
  header["diagnostics"] = diagnostics_document(request.path, compiled.diagnostics, compiled.errors);
  header["text"] = printed_diagnostics(compiled, request.path);
  return compiled.value.has_value();
}

void over_budget(Json& header, const FaceLimitError& e) {
  header["over_budget"] = true;
  header["predicted_faces"] = e.faces == ~Count(0) ? std::string("more than 2^128") : to_string(e.faces);
  header["max_faces"] = e.limit;
  header["error"] = e.what();
}

// Each panel's box, from its faces (a facade run gives each face its panel's index as its root).
Json panel_bounds(const std::vector<FacadePanelInfo>& panels, const StudioMesh& mesh) {
  std::vector<std::array<float, 6>> boxes(panels.size(),
                                          {INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY});
  const MeshArrays& faces = mesh.faces;
  std::size_t corner = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    auto& box = boxes.at(faces.root[f]);
    for (std::size_t c = 0; c < faces.face_sizes[f]; ++c, ++corner)
      for (int axis = 0; axis < 3; ++axis) {
        const float v = faces.positions[corner][axis];
        box[axis] = std::min(box[axis], v);
        box[axis + 3] = std::max(box[axis + 3], v);
      }
  }
  Json out = Json::array();
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Json bounds = Json::array();
    for (float v : boxes[i]) bounds.push_back(std::isfinite(v) ? Json(v) : Json(nullptr));
    out.push_back({{"index", i}, {"file", panels[i].file}, {"generation", panels[i].generation}, {"bounds", bounds}});
  }
  return out;
}

}  // namespace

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
  Json header = {{"ok", false}, {"cancelled", false}, {"over_budget", false}};
  try {
    return is_facade_file(request.path) ? run_facade(request, header, *cancel) : run_program(request, header, *cancel);
  } catch (const StudioBusy&) {  // an HTTP answer, not a mesh's
    throw;
  } catch (const FaceLimitError& e) {
    over_budget(header, e);
  } catch (const std::exception& e) {  // a generation past the last that runs, a start mesh unread
    header["ok"] = false;
    header["error"] = e.what();
  }
  return encode_mesh(header);
}

// The plan's run, made into a mesh prepared for its counts, and its header's last fields
// (`describe` adds what depends on the run). Cancelled: the header says so, and no arrays follow.
EncodedMesh LiveRuns::mesh_answer(Json& header, const std::atomic<bool>& cancel, Plan& plan, const Describe& describe) {
  // The slot is taken for the run alone: text with errors is answered at once, and a compilation
  // held up (an import being read) holds no slot. It waits as long as no newer run replaces it.
  const std::optional<RunSlots::Held> held = slots_.take(cancel);
  if (!held) {
    header["cancelled"] = true;
    return encode_mesh(header);
  }
  const std::shared_ptr<StudioMesh> mesh = meshes_->take();
  ArrayOutput arrays(plan, mesh->faces, ArraySettings{.indexed = false, .measured = true});
  const RunReport report = execute(plan, {&arrays.sink()});
  if (report.cancelled) {
    header["cancelled"] = true;
    return encode_mesh(header);
  }
  arrays.close();
  const auto encoding = Clock::now();
  mesh->index();
  describe(header, *mesh, report);
  header["materials"] = plan.material_names();
  header["faces"] = mesh->face_count();
  header["corners"] = mesh->corner_count();
  header["triangles"] = mesh->triangle_count();
  header["seconds"]["run"] = report.seconds;
  header["seconds"]["encode"] = since(encoding);
  return encode_mesh(header, mesh, plan.is_facade());
}

// The settings of a live run: within the budget, cancelled by a newer run of its channel.
RunSettings LiveRuns::live_settings(const RunRequest& request, const std::atomic<bool>& cancel) const {
  RunSettings settings;
  settings.max_faces = std::min(request.max_faces.value_or(face_budget_), face_budget_);
  settings.seed = request.seed;
  settings.cancel = &cancel;
  return settings;
}

EncodedMesh LiveRuns::run_program(const RunRequest& request, Json& header, const std::atomic<bool>& cancel) {
  const auto begin = Clock::now();
  const Compilation<Program> compiled = compile_program(request, workspace_);
  header["generation"] = request.generation;
  header["command"] = equivalent_command(request);
  header["seconds"] = {{"compile", since(begin)}};
  if (!compiled_into(compiled, request, header)) return encode_mesh(header);
  const Program& program = *compiled.value;
  header["rule_names"] = program.rule_names();
  header["params"] = parameters_document(program);

  RunSettings settings = live_settings(request, cancel);
  settings.generations = request.generation;
  Plan plan = anygeo::plan(program, settings);
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;  // the budget, before any work
  // The generations past this one, for the page's slider: what each would draw.
  header["predicted"] = predictions(plan.counts_by_generation(request.generation + 3), request.generation + 1);
  return mesh_answer(header, cancel, plan, [&](Json& h, const StudioMesh&, const RunReport& report) {
    h["stats"] = stats_document(request.path, report.generations, run_summary(request.generation, report.seconds));
  });
}

EncodedMesh LiveRuns::run_facade(const RunRequest& request, Json& header, const std::atomic<bool>& cancel) {
  const auto begin = Clock::now();
  const Compilation<Facade> compiled = compile_facade(request, workspace_);
  header["command"] = equivalent_command(request);
  header["seconds"] = {{"compile", since(begin)}};
  if (!compiled_into(compiled, request, header)) return encode_mesh(header);
  const Facade& facade = *compiled.value;
  Plan plan = anygeo::plan(facade, live_settings(request, cancel));
  header["generation"] = plan.generation();
  header["rule_names"] = facade.rule_names();
  header["params"] = Json::array();
  header["predicted"] = Json::array();
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;
  return mesh_answer(header, cancel, plan, [&](Json& h, const StudioMesh& mesh, const RunReport&) {
    h["stats"] = nullptr;  // --stats is for rule files
    h["panels"] = panel_bounds(plan.panels(), mesh);
  });
}

}  // namespace anygeo::studio
