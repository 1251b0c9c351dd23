#include "io/scene.hpp"

#include <limits>
#include <utility>

namespace anygeo {

// Without counts, the arrays gather every part into one chunk (none is ever large enough to be
// handed over before the end) and deliver it whole at close().
SceneSink::SceneSink(int generation, bool measured, bool materials, std::optional<MeshCounts> counts) {
  scene_.generation = generation;
  const ArraySettings settings{.indexed = false, .measured = measured};
  if (counts)
    arrays_ = std::make_unique<ArrayMeshSink>(generation, settings, materials, scene_.faces, *counts, true);
  else
    arrays_ = std::make_unique<ArrayMeshSink>(generation, settings, materials, std::numeric_limits<std::size_t>::max(),
                                              [this](MeshArrays&& whole) { scene_.faces = std::move(whole); });
}

const Scene& SceneSink::scene() {
  if (std::exchange(closed_, true)) return scene_;
  arrays_->close();
  scene_.starts.reserve(scene_.faces.face_sizes.size() + 1);
  for (const std::uint8_t size : scene_.faces.face_sizes) scene_.starts.push_back(scene_.starts.back() + size);
  return scene_;
}

}  // namespace anygeo
