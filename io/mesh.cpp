#include "io/mesh.hpp"

#include <bit>

namespace anygeo {

void MeshSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != generation_) return;
  for (std::size_t i = begin; i < begin + count; ++i) {
    for (int c = 0; c < batch.size(); ++c) {
      const std::array<float, 3> p{batch.plane(c * 3)[i], batch.plane(c * 3 + 1)[i], batch.plane(c * 3 + 2)[i]};
      const std::array<std::uint32_t, 3> key{std::bit_cast<std::uint32_t>(p[0]), std::bit_cast<std::uint32_t>(p[1]),
                                             std::bit_cast<std::uint32_t>(p[2])};
      auto [it, inserted] = index_of_.try_emplace(key, static_cast<std::uint32_t>(mesh_.vertices.size()));
      if (inserted) mesh_.vertices.push_back(p);
      mesh_.indices.push_back(it->second);
    }
    mesh_.face_starts.push_back(static_cast<std::uint32_t>(mesh_.indices.size()));
  }
}

}  // namespace anygeo
