// The last generation as an indexed mesh file, streamed: OBJ and PLY writers share this.
//
// Welding (making bit-identical corners one vertex) is a choice of cost:
//   Weld::unit   (the default) welds within each unit of work, the subtree of one face a stage
//                above the last generation (a few thousand faces). Parts weld and encode in
//                parallel; a vertex on the border between two units is written once for each.
//   Weld::global welds across the whole mesh, every shared corner written once. It keeps a hash
//                table of every vertex (48 bytes each) and welds and encodes on one thread.
//   Weld::none   writes every face's corners as vertices of their own: no table at all, parts
//                encode in parallel, and the vertex count is the corner count, known in advance.
// Whichever, the file is the same for every thread count and task size.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/anygeo.hpp"
#include "io/encoded_bytes.hpp"
#include "io/vertex_welder.hpp"
#include "runtime/sink.hpp"

namespace anygeo {

// What a mesh file says besides its faces.
struct MeshInfo {
  int generation = 0;
  Weld weld = Weld::unit;
  std::string comment;
  std::vector<std::string> rule_names;  // by rule index: each face records the rule that made it
  // Where known: unwelded, a PLY file's layout is then known before the first face, and every
  // part writes its vertices and faces at their final places (the run must make exactly these).
  std::optional<MeshCounts> predicted;
  // By material index, 0 the faces that have none (""). Empty where the program names no material:
  // its files then say nothing of materials, byte for byte as before there were any.
  std::vector<std::string> materials;
};

class MeshSink : public Sink {
 public:
  MeshSink(int generation, Weld weld, bool materials)
      : generation_(generation), weld_(weld), materials_read_(materials) {}
  // Unwelded, a face's vertex numbers are its corners' places in order: a sink that writes no
  // numbers (arrays of the corners alone) need not keep them.
  void keep_no_indices() { indices_kept_ = weld_ != Weld::none; }
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  void unit_done() override;
  std::unique_ptr<Sink> fork() override;
  void sequence(Sink& sink) override;
  void finish(Sink& sink) override;
  void join(Sink& sink) override;

  // Writes what only the end knows (headers, counts) and closes the mesh; commit the file after.
  virtual void close() = 0;
  std::uint64_t vertex_count() const { return vertices_written_; }
  std::uint64_t face_count() const { return faces_written_; }
  int generation() const { return generation_; }
  Weld weld() const { return weld_; }
  bool has_materials() const { return materials_read_; }

 protected:
  // One part's faces, as the library records faces: vertices, then each face's size, vertex
  // numbers (face_corners; face_starts is not kept) and attributes, materials only where the
  // program has some. Vertex numbers are local (add index_offset) until joined globally. Files lay
  // out each unit's vertices and faces together, so that the bytes do not depend on how units
  // were grouped into parts.
  MeshArrays columns_;
  struct UnitEnd {
    std::size_t vertices, faces, indices;
  };
  std::vector<UnitEnd> unit_ends_;
  std::uint64_t index_offset_ = 0;
  // The part encoded for the file.
  EncodedBytes bytes_;

  virtual std::unique_ptr<MeshSink> make_part() const = 0;
  // Encodes columns_.positions, columns_.face_sizes and columns_.face_corners (+ index_offset_) into bytes_.
  virtual void encode() = 0;
  // Writes a part's encoded bytes to the file.
  virtual void write(MeshSink& part) = 0;

 private:
  void weld_globally(MeshSink& part);

  int generation_;
  Weld weld_;
  bool materials_read_;  // batches keep materials only where the program has some
  bool indices_kept_ = true;
  VertexWelder unit_vertices_;
  VertexWelder global_vertices_;
  std::uint64_t vertices_written_ = 0;
  std::uint64_t faces_written_ = 0;
};

// OBJ: `v x y z` with each coordinate the shortest text that reads back to the same float32,
// then `f a b c ...` (1-based), each unit's vertices before its faces; faces are grouped by the
// rule that made them (`g g5_Q12`). With materials: `mtllib NAME.mtl` after the comment (the
// library is material_library's, written beside the file), and `usemtl` where the material changes,
// after each group line and at each unit's start (so that no reader carries one across a group).
std::unique_ptr<MeshSink> make_obj_sink(class AtomicFile& file, const MeshInfo& info);
// PLY: binary little-endian, float32 vertices; faces as uchar count + int32 indices, then
// rule (the index of the rule that made the face; the header's comments name them) and uint root
// (the start face it descends from). The rule is a uchar for up to 255 rules, a ushort for up to
// 65535, a uint beyond; start faces carry the type's maximum (255, 65535, 2^32 - 1). With
// materials, a `material` property follows (the index; uchar, ushort or uint by the same rule,
// 0 for none) and the header names each (`comment material 1 brass`).
std::unique_ptr<MeshSink> make_ply_sink(class AtomicFile& file, const MeshInfo& info);
// The PLY header of a mesh of these counts. Its length does not depend on them: the writer
// rewrites it in place at the end, and a merge of parts writes the whole run's.
std::string ply_header(const MeshInfo& info, std::uint64_t vertices, std::uint64_t faces);
// Bytes of the face element's rule property in a file of `rules` rules (and of its material
// property, of `rules` materials).
std::size_t ply_rule_bytes(std::size_t rules);

}  // namespace anygeo
