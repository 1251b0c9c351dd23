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

// An allocator whose resize() leaves new elements uninitialised: filling a mesh's arrays from
// several threads then touches each fresh page once, on the thread that fills it, instead of
// first zeroing them all on one (fresh pages are slow to touch).
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <typename T>
using MeshArray = std::vector<T, UninitialisedAllocator<T>>;

struct MeshArrays {
  MeshArray<std::array<float, 3>> positions;
  MeshArray<std::uint8_t> face_sizes;
  MeshArray<std::uint32_t> face_corners;  // 0-based, into the positions of every chunk delivered so far
  MeshArray<std::uint64_t> face_starts;   // each face's first entry in this chunk's face_corners
  MeshArray<std::uint32_t> rule, root;    // per face: its maker (kStartShape for a start face), its start face
};

class ArrayMeshSink final : public MeshSink {
 public:
  // The whole mesh, into arrays sized before the run (its faces and corners are known exactly
  // then, and its vertices are at most its corners): each part copies its faces into its own
  // place in parallel, as the writers format theirs. take() it after close().
  ArrayMeshSink(int generation, Weld weld, std::uint64_t faces, std::uint64_t corners);
  // Chunks of at least `chunk_faces` faces (the last may hold fewer), in the file's order, handed
  // over from one thread at a time: the run's serial join. For runs too large to hold.
  using Deliver = std::function<void(MeshArrays&& chunk)>;
  ArrayMeshSink(int generation, Weld weld, std::size_t chunk_faces, Deliver deliver);

  void sequence(Sink& part) override;
  void close() override;
  MeshArrays take() { return std::move(whole_); }

 protected:
  std::unique_ptr<MeshSink> make_part() const override;
  void encode() override;
  void write(MeshSink& part) override;

 private:
  ArrayMeshSink(int generation, Weld weld, MeshArrays* whole);  // a part of a whole mesh
  void place(MeshArrays& into) const;

  MeshArrays whole_;
  MeshArrays* into_ = nullptr;  // the whole mesh being filled, of this sink or the one it is a part of
  std::size_t face_at_ = 0, corner_at_ = 0;  // a part's place in it; the whole's next free place
  std::size_t chunk_faces_ = 0;
  Deliver deliver_;
  MeshArrays chunk_;
};

}  // namespace anygeo
