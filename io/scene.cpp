#include "io/scene.hpp"

#include <utility>

namespace anygeo {

SceneSink::SceneSink(int generation, bool measured, bool materials)
    : arrays_(generation, ArraySettings{.indexed = false, .measured = measured}, materials, 1,
              [this](MeshArrays&& part) { deliver(std::move(part)); }) {
  scene_.generation = generation;
}

template <typename Column>
static void append(Column& to, const Column& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// The first part is taken as it is; later ones are appended.
void SceneSink::deliver(MeshArrays&& part) {
  for (const std::uint8_t size : part.face_sizes) scene_.starts.push_back(scene_.starts.back() + size);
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
  if (!std::exchange(closed_, true)) arrays_.close();
  return scene_;
}

}  // namespace anygeo
