#include "io/scene.hpp"

#include <utility>

namespace anygeo {

SceneSink::SceneSink(int generation, bool measured, bool materials, std::optional<MeshCounts> counts) {
  scene_.generation = generation;
  const ArraySettings settings{.indexed = false, .measured = measured};
  if (counts)
    arrays_ = std::make_unique<ArrayMeshSink>(generation, settings, materials, scene_.faces, *counts, true);
  else
    arrays_ = std::make_unique<ArrayMeshSink>(generation, settings, materials, 1,
                                              [this](MeshArrays&& part) { deliver(std::move(part)); });
}

template <typename Column>
static void append(Column& to, const Column& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// The first part is taken as it is; later ones are appended.
void SceneSink::deliver(MeshArrays&& part) {
  MeshArrays& f = scene_.faces;
  if (f.face_sizes.empty()) {
    f = std::move(part);
    return;
  }
  append(f.positions, part.positions);
  append(f.face_sizes, part.face_sizes);
  append(f.rule, part.rule);
  append(f.root, part.root);
  append(f.material, part.material);
  append(f.generation_made, part.generation_made);
  append(f.area, part.area);
  append(f.jaggedness, part.jaggedness);
}

const Scene& SceneSink::scene() {
  if (std::exchange(closed_, true)) return scene_;
  arrays_->close();
  scene_.starts.reserve(scene_.faces.face_sizes.size() + 1);
  for (const std::uint8_t size : scene_.faces.face_sizes) scene_.starts.push_back(scene_.starts.back() + size);
  return scene_;
}

}  // namespace anygeo
