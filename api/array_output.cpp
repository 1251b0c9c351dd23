#include <memory>

#include "api/anygeo.hpp"
#include "io/array_mesh_sink.hpp"

namespace anygeo {

struct ArrayOutput::State {
  std::unique_ptr<ArrayMeshSink> sink;
};

ArrayOutput::ArrayOutput(const Plan& plan, MeshArrays& into, ArraySettings settings)
    : state_(std::make_unique<State>()) {
  const PredictedCounts& last = plan.counts();
  state_->sink = std::make_unique<ArrayMeshSink>(plan.generation(), settings, !plan.material_names().empty(), into,
                                                 MeshCounts{static_cast<std::uint64_t>(last.faces),
                                                            static_cast<std::uint64_t>(last.corners)},
                                                 last.exact);
}

ArrayOutput::ArrayOutput(const Plan& plan, std::size_t chunk_faces, Deliver deliver, ArraySettings settings)
    : state_(std::make_unique<State>()) {
  state_->sink = std::make_unique<ArrayMeshSink>(plan.generation(), settings, !plan.material_names().empty(),
                                                 chunk_faces, std::move(deliver));
}

ArrayOutput::~ArrayOutput() = default;

Sink& ArrayOutput::sink() { return *state_->sink; }

void ArrayOutput::close() { state_->sink->close(); }

}  // namespace anygeo
