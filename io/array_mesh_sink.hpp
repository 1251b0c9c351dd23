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

// Fresh pages are slow to touch here: a mesh's arrays of generation 9 (320 MB) took 85,000 page
// faults and 0.3 s of the kernel's time in 4 kB pages. So large arrays are asked for in huge pages
// (2 MB, where the kernel gives them on request), and resize() leaves new elements uninitialised:
// each page is touched once, by the thread that fills it, instead of first zeroed on one thread.
void* allocate_large(std::size_t bytes);
void free_large(void* p, std::size_t bytes) noexcept;
inline constexpr std::size_t kLargeArrayBytes = std::size_t(4) << 20;

template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n * sizeof(T) < kLargeArrayBytes) return std::allocator<T>::allocate(n);
    return static_cast<T*>(allocate_large(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kLargeArrayBytes) return std::allocator<T>::deallocate(p, n);
    free_large(p, n * sizeof(T));
  }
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
  MeshArray<std::uint32_t> face_corners;    // 0-based, into the positions of every chunk delivered so far
  MeshArray<std::uint64_t> face_starts;     // each face's first entry in this chunk's face_corners
  MeshArray<std::uint32_t> rule, root;      // per face: its rule (kStartShape for a start face), its start face
  MeshArray<std::uint32_t> material;        // per face, an index into Subdivision::materials; empty without materials
  MeshArray<std::uint8_t> generation_made;  // per face, the generation it was made in (FaceBatch::generation_made)
};

class ArrayMeshSink final : public MeshSink {
 public:
  // The whole mesh, into arrays sized before the run (its faces and corners are known then, or
  // at most so many where faces choose by their geometry, and its vertices are at most its
  // corners): each part copies its faces into its own place in parallel, as the writers format
  // theirs. take() it after close(). `exact`: fewer faces than `faces` is an error, not a bound.
  // `materials`: whether the program has materials, which only then are kept per face.
  ArrayMeshSink(int generation, Weld weld, std::uint64_t faces, std::uint64_t corners, bool exact = true,
                bool materials = false);
  // Chunks of at least `chunk_faces` faces (the last may hold fewer), in the file's order, handed
  // over from one thread at a time: the run's serial join. For runs too large to hold.
  using Deliver = std::function<void(MeshArrays&& chunk)>;
  ArrayMeshSink(int generation, Weld weld, std::size_t chunk_faces, Deliver deliver, bool materials = false);

  void sequence(Sink& sink) override;
  void close() override;
  MeshArrays take() { return std::move(whole_); }

 protected:
  std::unique_ptr<MeshSink> make_part() const override;
  void encode() override;
  void write(MeshSink& sink) override;

 private:
  ArrayMeshSink(int generation, Weld weld, bool materials, MeshArrays* whole);  // a part of a whole mesh
  void place(MeshArrays& into) const;

  MeshArrays whole_;
  MeshArrays* into_ = nullptr;               // the whole mesh being filled, of this sink or the one it is a part of
  std::size_t face_at_ = 0, corner_at_ = 0;  // a part's place in it; the whole's next free place
  std::size_t chunk_faces_ = 0;
  bool exact_ = true;
  Deliver deliver_;
  MeshArrays chunk_;
};

}  // namespace anygeo
