// The last generation as arrays in memory (MeshArrays: the Python module's meshes, the studio's
// page), welded exactly as the OBJ and PLY writers weld: the same vertices, in the same order, as
// the file would hold. What ArrayOutput (api/anygeo.hpp) runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "api/anygeo.hpp"
#include "io/mesh_sink.hpp"

namespace anygeo {

class ArrayMeshSink final : public MeshSink {
 public:
  // The whole mesh, into arrays sized before the run (its faces and corners are known then, or
  // at most so many where faces choose by their geometry, and its vertices are at most its
  // corners): each part copies its faces into its own place in parallel, as the writers format
  // theirs. `exact`: fewer faces than `counts` is an error, not a bound. `materials`: whether the
  // program has materials, which only then are kept per face.
  ArrayMeshSink(int generation, const ArraySettings& settings, bool materials, MeshArrays& into, MeshCounts counts,
                bool exact);
  // Chunks of at least `chunk_faces` faces (the last may hold fewer), in the file's order, handed
  // over from one thread at a time: the run's serial join. For runs too large to hold.
  ArrayMeshSink(int generation, const ArraySettings& settings, bool materials, std::size_t chunk_faces,
                ArrayOutput::Deliver deliver);

  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  void sequence(Sink& sink) override;
  void close() override;

 protected:
  std::unique_ptr<MeshSink> make_part() const override;
  void encode() override;
  void write(MeshSink& sink) override;

 private:
  // A part of a whole mesh (`whole`) or of a chunked one (null).
  ArrayMeshSink(int generation, const ArraySettings& settings, bool materials, MeshArrays* whole);

  ArraySettings settings_;
  MeshArrays* into_ = nullptr;               // the whole mesh being filled, of this sink or the one it is a part of
  std::size_t face_at_ = 0, corner_at_ = 0;  // a part's place in it; the whole's next free place
  std::size_t chunk_faces_ = 0;
  bool exact_ = true;
  ArrayOutput::Deliver deliver_;
  MeshArrays chunk_;
  // measure_faces' output for one vector of lanes.
  std::vector<float> lane_area_, lane_perimeter_, lane_jaggedness_;
  std::vector<std::uint8_t> lane_non_finite_;
};

}  // namespace anygeo
