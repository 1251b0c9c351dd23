// The last generation as arrays in memory (the Python module's meshes), welded exactly as the OBJ
// and PLY writers weld: the same vertices, in the same order, as the file would hold.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "io/mesh_sink.hpp"

namespace anygeo {

struct MeshArrays {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::uint8_t> face_sizes;
  std::vector<std::uint32_t> face_corners;  // 0-based, into the positions of every chunk delivered so far
  std::vector<std::uint32_t> rule, root;    // per face: its maker (kStartShape for a start face), its start face
};

// Delivers the arrays in chunks of at least `chunk_faces` faces (the last may hold fewer), in the
// file's order, from one thread at a time: the run's serial join.
class ArrayMeshSink final : public MeshSink {
 public:
  using Deliver = std::function<void(MeshArrays&& chunk)>;
  ArrayMeshSink(int generation, Weld weld, std::size_t chunk_faces, Deliver deliver);
  // Room for a chunk of this many faces and corners, so that it is filled without reallocating.
  void reserve(std::size_t faces, std::size_t corners);
  void close() override;  // delivers what is left

 protected:
  std::unique_ptr<MeshSink> make_part() const override;
  void encode() override;
  void write(MeshSink& part) override;

 private:
  std::size_t chunk_faces_;
  Deliver deliver_;
  MeshArrays chunk_;
};

}  // namespace anygeo
