// A run decided before any face is made: start faces in their frames, counts predicted once, the
// face limit's verdict, file sizes, titles and tables, for rule files and facades alike.
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "api/anygeo.hpp"
#include "api/plan_state.hpp"
#include "api/program_state.hpp"
#include "program/bytecode.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/face_path.hpp"

namespace anygeo {
namespace {

// The settings' start faces moved into the frames they are subdivided in, and the placement that
// takes each one's descendants back into the world (none when nothing moves).
std::vector<Placement> place_start(Subdivision& subdivision, RunSettings& settings) {
  if (settings.start) {
    subdivision.start = std::move(*settings.start);  // a mesh's faces may be millions: moved, not copied
    settings.start.reset();
  }
  std::vector<Placement> placements;
  switch (settings.frame) {
    case StartFrame::world: break;
    case StartFrame::direction: {
      const Placement frame = direction_frame(settings.direction);
      for (Face& face : subdivision.start)
        for (auto& corner : face) corner = unturn(frame, corner);
      placements.assign(subdivision.start.size(), frame);
      break;
    }
    case StartFrame::face:
      for (Face& face : subdivision.start) {
        Face local;
        placements.push_back(face_frame(face, local));
        face = std::move(local);
      }
      break;
  }
  return placements;
}

// A panel's subdivision with its start in its own frame, and the placement into the world.
Subdivision panel_subdivision(const FacadeLayout& layout, const FacadePanel& panel,
                              std::vector<Placement>& placements) {
  Subdivision subdivision = *layout.subdivisions[panel.subdivision];
  Placement placement;
  if (panel.mesh_face.empty()) {
    placement = panel_placement(panel.x, panel.y, panel.width, panel.height, panel.mirror, panel.rotate);
  } else {
    Face local;
    placement = face_frame(panel.mesh_face, local);
    subdivision.start = {local};
  }
  placements.assign(subdivision.start.size(), placement);
  return subdivision;
}

// Counts of a facade: its panels' last generations added up. Their mean is there while every
// panel's is.
void add_counts(PredictedCounts& sum, const PredictedCounts& panel) {
  for (int s = 0; s <= kMaxFaceSize; ++s) sum.by_size[s] += panel.by_size[s];
  sum.faces += panel.faces;
  sum.corners += panel.corners;
  sum.overflow |= panel.overflow;
  sum.exact &= panel.exact;
  sum.carried |= panel.carried;
  if (sum.expected && panel.expected) {
    for (int s = 0; s <= kMaxFaceSize; ++s) sum.expected->by_size[s] += panel.expected->by_size[s];
    sum.expected->faces += panel.expected->faces;
    sum.expected->corners += panel.expected->corners;
  } else {
    sum.expected.reset();
  }
}

}  // namespace

FaceLimitError::FaceLimitError(std::string subject, Count faces, std::uint64_t limit, bool bound,
                               std::optional<double> expected)
    : std::runtime_error(
          fmt::format("{} {} {} faces{}, more than the limit of {}", subject, bound ? "may have up to" : "has",
                      faces == ~Count(0) ? std::string("more than 2^128") : to_string(faces, true),
                      expected ? fmt::format(" (about {} by the mean over seeds)", about(*expected)) : "",
                      to_string(limit, true))),
      subject(std::move(subject)),
      faces(faces),
      limit(limit),
      bound(bound),
      expected(expected) {}

std::optional<FaceLimitError> over_limit(std::string subject, const PredictedCounts& counts, std::uint64_t limit) {
  if (!counts.overflow && counts.faces <= limit) return std::nullopt;
  return FaceLimitError(std::move(subject), counts.overflow ? ~Count(0) : counts.faces, limit, !counts.exact,
                        !counts.exact && counts.expected ? std::optional<double>(counts.expected->faces)
                                                         : std::nullopt);
}

RunState::RunState(Subdivision subdivision_, RunSettings settings_, std::vector<Placement> placements_, int relabelled_,
                   Renumbering renumbering_)
    : subdivision(std::move(subdivision_)),
      settings(std::move(settings_)),
      placements(std::move(placements_)),
      relabelled(relabelled_ < 0 ? settings.generations : relabelled_),
      renumbering(renumbering_),
      counts(predict_counts(subdivision, scheduled_generations(settings.generations), settings.unmatched)) {}

Plan plan(const Program& program, RunSettings settings) {
  if (settings.generations > kMaxRunGenerations)
    throw std::runtime_error(fmt::format("a run goes to generation {} at most", kMaxRunGenerations));
  auto state = std::make_unique<Plan::State>();
  state->name = program.name();
  state->generation = settings.generations;
  state->rule_names = program.rule_names();
  state->materials = program.material_names();
  Subdivision subdivision = program.subdivision();
  std::vector<Placement> placements = place_start(subdivision, settings);
  state->settings = settings;
  state->runs.push_back(std::make_unique<RunState>(std::move(subdivision), std::move(settings), std::move(placements),
                                                   -1, Renumbering{}));
  state->last = state->runs.front()->last();
  state->refusal = over_limit(fmt::format("generation {}", state->generation), state->last, state->settings.max_faces);
  return Plan(std::move(state));
}

Plan plan(const Facade& facade, const RunSettings& settings) {
  const Facade::State& source = facade.state();
  const FacadeLayout& layout = source.layout;
  auto state = std::make_unique<Plan::State>();
  state->name = facade.name();
  state->facade = true;
  state->settings = settings;
  state->rule_names = facade.rule_names();
  state->materials = facade.material_names();
  for (const FacadePanel& p : layout.panels) state->generation = std::max(state->generation, p.generation);
  state->last.expected.emplace();
  for (std::size_t i = 0; i < layout.panels.size(); ++i) {
    const FacadePanel& p = layout.panels[i];
    std::vector<Placement> placements;
    Subdivision subdivision = panel_subdivision(layout, p, placements);
    RunSettings panel = settings;
    panel.max_faces = std::numeric_limits<std::uint64_t>::max();
    panel.generations = p.generation;
    // Each panel draws its own chances: panels of one rule file are not copies of each other.
    panel.seed = path_step(settings.seed, static_cast<std::uint64_t>(i));
    // Its statistics give the facade's faces, which need no measures.
    panel.statistics = true;
    panel.measure = false;
    panel.start.reset();
    panel.frame = StartFrame::world;
    panel.part = RunPart{};
    auto run =
        std::make_unique<RunState>(std::move(subdivision), std::move(panel), std::move(placements), state->generation,
                                   Renumbering{source.rule_offsets[p.subdivision], static_cast<std::int64_t>(i),
                                               source.materials.empty() ? nullptr
                                                                        : &source.material_maps[p.subdivision]});
    const PredictedCounts& last = run->last();
    add_counts(state->last, last);
    state->panels.push_back(
        {layout.subdivisions[p.subdivision]->source_name, p.generation, last.faces, last.corners, last.exact});
    state->runs.push_back(std::move(run));
  }
  if (state->last.exact) state->last.expected.reset();
  state->facade_source = facade;
  state->refusal = over_limit("the facade", state->last, settings.max_faces);
  return Plan(std::move(state));
}

Plan::Plan(std::unique_ptr<State> state) : state_(std::move(state)) {}
Plan::Plan(Plan&&) noexcept = default;
Plan& Plan::operator=(Plan&&) noexcept = default;
Plan::~Plan() = default;

const std::string& Plan::name() const { return state_->name; }
bool Plan::is_facade() const { return state_->facade; }
int Plan::generation() const { return state_->generation; }
const PredictedCounts& Plan::counts() const { return state_->last; }

std::vector<PredictedCounts> Plan::counts_by_generation(int last) const {
  if (state_->facade) return {};
  const RunState& run = *state_->runs.front();
  if (last < 0) last = state_->generation;
  if (static_cast<std::size_t>(last) >= run.counts.size())
    return predict_counts(run.subdivision, last, run.settings.unmatched);
  return {run.counts.begin(), run.counts.begin() + last + 1};
}

const std::vector<FacadePanelInfo>& Plan::panels() const { return state_->panels; }
const FaceLimitError* Plan::refusal() const { return state_->refusal ? &*state_->refusal : nullptr; }

FileSize Plan::file_size(Format format) const {
  const PredictedCounts& last = state_->last;
  FileSize size{static_cast<double>(last.corners) * bytes_per_corner(format), std::nullopt};
  if (!last.exact && last.expected) size.expected_bytes = last.expected->corners * bytes_per_corner(format);
  return size;
}

std::optional<MeshCounts> Plan::mesh() const {
  if (state_->settings.part.count > 1) return std::nullopt;  // the counts are the whole run's
  const PredictedCounts& last = state_->last;
  // A bound (faces that choose by their geometry) is no vertex count: such a PLY appends.
  if (last.overflow || !last.exact || last.corners > std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
  return MeshCounts{static_cast<std::uint64_t>(last.faces), static_cast<std::uint64_t>(last.corners)};
}

const std::vector<std::string>& Plan::rule_names() const { return state_->rule_names; }
const std::vector<std::string>& Plan::material_names() const { return state_->materials; }

std::string Plan::title() const {
  const std::string faces = to_string(state_->last.faces, true);
  if (state_->facade) return fmt::format("{}: {} panels, {} faces", state_->name, state_->panels.size(), faces);
  return fmt::format("{}, generation {}, {} faces", state_->name, state_->generation, faces);
}

const RunSettings& Plan::settings() const { return state_->settings; }

PartSlice Plan::slice() const {
  if (state_->facade) throw std::logic_error("a facade's run has no parts");
  return state_->runs.front()->ready_scheduler().slice();
}

std::vector<PredictedCounts> predict(const Program& program, const RunSettings& settings) {
  return predict_counts(program.subdivision(), settings.start ? *settings.start : program.subdivision().start,
                        settings.generations, settings.unmatched);
}

}  // namespace anygeo
