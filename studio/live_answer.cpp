#include "studio/live_answer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "api/documents.hpp"
#include "studio/run_slots.hpp"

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

// One request's answer, and what it is made with.
struct LiveAnswer {
  const RunRequest& request;
  const Workspace& workspace;
  std::uint64_t face_budget;
  const std::atomic<bool>& cancel;
  const LiveRunPlace& place;

  // What the header says of a run once it is made, besides its mesh.
  using Describe = std::function<void(Json&, const StudioMesh&, const RunReport&)>;
  EncodedMesh mesh_answer(Json& header, Plan& plan, const Describe& describe) const;
  RunSettings live_settings() const;
  EncodedMesh run_program(Json& header) const;
  EncodedMesh run_facade(Json& header) const;
};

}  // namespace

// The plan's run, made into a mesh prepared for its counts, and its header's last fields
// (`describe` adds what depends on the run). Cancelled: the header says so, and no arrays follow.
EncodedMesh LiveAnswer::mesh_answer(Json& header, Plan& plan, const Describe& describe) const {
  // The slot is taken for the run alone: text with errors is answered at once, and a compilation
  // held up (an import being read) holds no slot. It waits as long as no newer run replaces it.
  std::shared_ptr<StudioMesh> mesh;
  RunReport report;
  const bool ran = place.in_slot([&] {
    mesh = place.mesh();
    ArrayOutput arrays(plan, mesh->faces, ArraySettings{.indexed = false, .measured = true});
    report = execute(plan, {&arrays.sink()});
    if (!report.cancelled) arrays.close();
  });
  if (!ran || report.cancelled) {
    header["cancelled"] = true;
    return encode_mesh(header);
  }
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
RunSettings LiveAnswer::live_settings() const {
  RunSettings settings;
  settings.max_faces = std::min(request.max_faces.value_or(face_budget), face_budget);
  settings.seed = request.seed;
  settings.cancel = &cancel;
  return settings;
}

EncodedMesh LiveAnswer::run_program(Json& header) const {
  const auto begin = Clock::now();
  // One compile for the run and for the editor's names (those of a file with errors too).
  const Analysis analysis = analyze_program(request, workspace);
  const Compilation<Program>& compiled = analysis.compiled;
  header["generation"] = request.generation;
  header["command"] = equivalent_command(request);
  header["seconds"] = {{"compile", since(begin)}};
  header["symbols"] = symbols_json(analysis);
  if (!compiled_into(compiled, request, header)) return encode_mesh(header);
  const Program& program = *compiled.value;
  header["rule_names"] = program.rule_names();
  header["params"] = parameters_document(program);
  header["chance"] = program.uses_chance();

  RunSettings settings = live_settings();
  settings.generations = request.generation;
  Plan plan = anygeo::plan(program, settings);
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;  // the budget, before any work
  // The generations past this one, for the page's slider: what each would draw.
  header["predicted"] = predictions(plan.counts_by_generation(request.generation + 3), request.generation + 1);
  return mesh_answer(header, plan, [&](Json& h, const StudioMesh&, const RunReport& report) {
    h["stats"] = stats_document(request.path, report.generations, run_summary(request.generation, report.seconds));
  });
}

EncodedMesh LiveAnswer::run_facade(Json& header) const {
  const auto begin = Clock::now();
  const Compilation<Facade> compiled = compile_facade(request, workspace);
  header["command"] = equivalent_command(request);
  header["seconds"] = {{"compile", since(begin)}};
  header["symbols"] = Json::array();  // facades are not analysed yet
  if (!compiled_into(compiled, request, header)) return encode_mesh(header);
  const Facade& facade = *compiled.value;
  Plan plan = anygeo::plan(facade, live_settings());
  header["generation"] = plan.generation();
  header["rule_names"] = facade.rule_names();
  header["params"] = Json::array();
  header["chance"] = facade.uses_chance();
  header["predicted"] = Json::array();
  if (const FaceLimitError* refused = plan.refusal()) throw *refused;
  return mesh_answer(header, plan, [&](Json& h, const StudioMesh& mesh, const RunReport&) {
    h["stats"] = nullptr;  // --stats is for rule files
    h["panels"] = panel_bounds(plan.panels(), mesh);
  });
}

EncodedMesh live_answer(const RunRequest& request, const Workspace& workspace, std::uint64_t face_budget,
                        const std::atomic<bool>& cancel, const LiveRunPlace& place) {
  const LiveAnswer answer{request, workspace, face_budget, cancel, place};
  Json header = {{"ok", false}, {"cancelled", false}, {"over_budget", false}};
  try {
    return is_facade_file(request.path) ? answer.run_facade(header) : answer.run_program(header);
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

}  // namespace anygeo::studio
