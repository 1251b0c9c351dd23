// The last generation's faces as an indexed mesh, with bit-identical vertices welded into one,
// so that neighbouring faces share their corners in OBJ and PLY.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "runtime/scheduler.hpp"

namespace anygeo {

struct Mesh {
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::uint32_t> face_starts{0};  // face f uses indices[face_starts[f] .. face_starts[f+1])
  std::vector<std::uint32_t> indices;

  std::size_t face_count() const { return face_starts.size() - 1; }
};

class MeshSink final : public FaceSink {
 public:
  explicit MeshSink(int generation) : generation_(generation) {}
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  const Mesh& mesh() const { return mesh_; }

 private:
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& k) const {
      std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
      h ^= (h >> 29) + k[1] * 0xBF58476D1CE4E5B9ull;
      h ^= (h >> 31) + k[2] * 0x94D049BB133111EBull;
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };
  int generation_;
  Mesh mesh_;
  std::unordered_map<std::array<std::uint32_t, 3>, std::uint32_t, KeyHash> index_of_;
};

}  // namespace anygeo
