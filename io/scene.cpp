#include "io/scene.hpp"

#include <algorithm>

#include "runtime/face_geometry.hpp"
#include "runtime/face_measures.hpp"

namespace anygeo {

void SceneSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != scene_.generation) return;
  if (measured_) {
    area_.resize(kVectorLanes);
    perimeter_.resize(kVectorLanes);
    jaggedness_.resize(kVectorLanes);
    non_finite_.resize(kVectorLanes);
  }
  const FaceMeasures out{area_.data(), perimeter_.data(), jaggedness_.data(), non_finite_.data()};
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes) {
    const std::size_t n = std::min(kVectorLanes, begin + count - at);
    if (measured_) measure_faces(batch, at, n, out);
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < batch.size(); ++c) scene_.corners.push_back(corner_of(batch, at + i, c));
      scene_.starts.push_back(static_cast<std::uint32_t>(scene_.corners.size()));
      scene_.rule.push_back(batch.rule()[at + i]);
      scene_.root.push_back(batch.root()[at + i]);
      if (materials_) scene_.material.push_back(batch.material()[at + i]);
      scene_.generation_made.push_back(batch.generation_made_in(at + i, generation));
      if (!measured_) continue;
      scene_.area.push_back(area_[i]);
      scene_.jaggedness.push_back(jaggedness_[i]);
    }
  }
}

void SceneSink::join(Sink& sink) {
  Scene& part = static_cast<SceneSink&>(sink).scene_;
  const auto base = static_cast<std::uint32_t>(scene_.corners.size());
  scene_.corners.insert(scene_.corners.end(), part.corners.begin(), part.corners.end());
  for (std::size_t f = 1; f < part.starts.size(); ++f) scene_.starts.push_back(base + part.starts[f]);
  scene_.rule.insert(scene_.rule.end(), part.rule.begin(), part.rule.end());
  scene_.root.insert(scene_.root.end(), part.root.begin(), part.root.end());
  scene_.material.insert(scene_.material.end(), part.material.begin(), part.material.end());
  scene_.generation_made.insert(scene_.generation_made.end(), part.generation_made.begin(), part.generation_made.end());
  scene_.area.insert(scene_.area.end(), part.area.begin(), part.area.end());
  scene_.jaggedness.insert(scene_.jaggedness.end(), part.jaggedness.begin(), part.jaggedness.end());
  const int generation = part.generation;
  part = Scene{};
  part.generation = generation;
}

}  // namespace anygeo
