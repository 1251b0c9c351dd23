// The last generation held whole, with each face's attributes and the seed's measures: what the
// pictures (PNG, SVG) and glTF need, since they sort, scale or index the whole mesh at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "api/anygeo.hpp"
#include "io/array_mesh_sink.hpp"

namespace anygeo {

struct Scene {
  int generation = 0;
  MeshArrays faces;                      // the face record, unindexed: every face's corners in order
  std::vector<std::uint32_t> starts{0};  // face f owns faces.positions[starts[f] .. starts[f+1])

  std::size_t face_count() const { return starts.size() - 1; }
  std::uint32_t size(std::size_t f) const { return starts[f + 1] - starts[f]; }
};

// Gathers a run's last generation into a Scene: the library's arrays (ArrayMeshSink), copied into
// place by the parts in parallel where the counts are known before (`counts`), else gathered in
// the run's order and handed over whole at the end.
class SceneSink {
 public:
  // `measured`: also the seed's area and jaggedness of every face, which only colouring by them reads.
  // `materials`: the program has materials, which batches then keep per face.
  explicit SceneSink(int generation, bool measured = false, bool materials = false,
                     std::optional<MeshCounts> counts = std::nullopt);
  Sink& sink() { return *arrays_; }
  // After the run: the scene of every face delivered.
  const Scene& scene();

 private:
  Scene scene_;
  std::unique_ptr<ArrayMeshSink> arrays_;
  bool closed_ = false;
};

}  // namespace anygeo
