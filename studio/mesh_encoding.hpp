// The page's mesh (docs/studio.md, "The mesh format"): the last generation as the arrays WebGL
// draws, every face's corners in order and not welded (faces are coloured flat), a triangle fan and
// the edges of each face, and what the page colours and picks faces by.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "api/documents.hpp"

namespace anygeo::studio {

struct StudioMesh {
  MeshArray<float> positions;  // corners × 3
  MeshArray<std::uint8_t> face_sizes;
  MeshArray<std::uint32_t> triangles;  // (corners - 2 × faces) × 3
  MeshArray<std::uint32_t> outline;    // corners × 2
  MeshArray<std::uint32_t> face_rule, face_root;
  MeshArray<std::uint32_t> face_material;  // an index into the header's materials; 0: none
  // The generation each face was made in: the run's last, but for a face kept, or left by its
  // guards, from an earlier one (FaceBatch::generation_made), and a facade panel's own.
  MeshArray<std::uint8_t> face_generation;
  MeshArray<float> face_area, face_jaggedness;
  std::size_t faces = 0, corners = 0;
  bool exact = true;  // false: faces and corners are a bound, which the run may not reach

  // Sized for a run whose counts are known before it starts, or bounded (guards decide in the
  // run: the mesh is then cut to what the run made). A mesh kept from an earlier run keeps its
  // memory: the arrays are never zeroed, each element is written once by the run.
  void prepare(std::size_t faces, std::size_t corners, bool exact);
  void cut(std::size_t faces, std::size_t corners);
  std::size_t triangle_count() const { return corners - 2 * faces; }

 private:
  // Each array with the length the counts give it.
  template <typename Fn>
  void each_array(Fn fn) {
    fn(positions, corners * 3);
    fn(face_sizes, faces);
    fn(triangles, triangle_count() * 3);
    fn(outline, corners * 2);
    fn(face_rule, faces);
    fn(face_root, faces);
    fn(face_material, faces);
    fn(face_generation, faces);
    fn(face_area, faces);
    fn(face_jaggedness, faces);
  }
};

// Fills a prepared StudioMesh: each part gathers its faces, is given its place in the run's order
// (sequence), then copies them there in parallel with the other parts (finish), as ArrayMeshSink
// does for the Python module's meshes.
class StudioMeshSink final : public Sink {
 public:
  // The faces of `generation`, the run's last (a facade's: its deepest panel's, as it labels them all).
  // `materials`: the rules name some, and the faces' material planes are kept up to date.
  StudioMeshSink(StudioMesh& mesh, int generation, bool materials);
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  std::unique_ptr<Sink> fork() override;
  void sequence(Sink& part) override;
  void finish(Sink& part) override;
  void join(Sink& part) override;
  // Cuts a bounded mesh to the faces made; throws std::logic_error when the run made fewer faces
  // than an exact prediction.
  void close();

 private:
  StudioMesh& mesh_;
  int generation_;
  bool materials_;
  std::size_t face_at_ = 0, corner_at_ = 0;  // a part's place in the mesh; the whole's next free place
  // A part's faces, kept from task to task (fresh memory is slow to touch).
  std::vector<float> positions_, areas_, jaggedness_;
  std::vector<std::uint8_t> sizes_, generations_;
  std::vector<std::uint32_t> rules_, roots_, face_materials_;
  // measure_faces' output for one vector of lanes.
  std::vector<float> lane_area_, lane_perimeter_, lane_jaggedness_;
  std::vector<std::uint8_t> lane_non_finite_;
};

// The response in pieces: "AGEO", the version, the header, then the arrays, each at a multiple of
// 8 bytes from the start, read where they lie in the mesh: a large mesh is written to the socket
// from there, not copied twice into fresh memory first (its page faults cost more than the run).
struct EncodedMesh {
  struct Piece {
    std::size_t offset;
    const char* data;
    std::size_t bytes;
  };
  std::string head;  // up to the first array
  std::vector<Piece> arrays;
  std::size_t size = 0;
  std::shared_ptr<const StudioMesh> mesh;  // what the pieces point into

  // Hands bytes [offset, offset + n) to `write`, in pieces; the padding between arrays is zeros.
  void write(std::size_t offset, std::size_t n, const std::function<void(const char*, std::size_t)>& write) const;
  std::string bytes() const;  // all of it, in one string
};

// The header given, with "arrays" added when there is a mesh. With `panels` (a facade's mesh),
// face_panel too: a facade run gives each face its panel as its root.
EncodedMesh encode_mesh(Json header, std::shared_ptr<const StudioMesh> mesh = nullptr, bool panels = false);

inline constexpr std::uint32_t kMeshFormatVersion = 1;

}  // namespace anygeo::studio
