// Faces as struct-of-arrays: a batch holds faces of one size, one lane per face, one plane of
// floats per (corner, axis), so that a rule's instruction is a loop over contiguous lanes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>

#include "api/anygeo.hpp"
#include "program/bytecode.hpp"
#include "runtime/lane_split.hpp"

namespace anygeo {

// Lanes one instruction runs over. A power of two, as DuckDB's vectors are: large enough that
// dispatch costs little per face, small enough that a rule's registers (O10 needs about 90) stay
// in the core's L2 cache between instructions.
inline constexpr std::size_t kVectorLanes = 1024;

// Planes are this many floats (one cache line) further apart than their capacity needs: with a
// power-of-two stride, the 24 planes of an octagon would all fall into the same cache sets, and a
// loop touching every corner at once (a hand-written rule, the face measures) would evict itself.
// They also hold what a guard's split writes past a plane's last lane.
inline constexpr std::size_t kPlanePadding = 16;
static_assert(kPlanePadding >= LaneSplit::kSpill);

struct LooseFace;

// Planes start on a cache line (kPlaneAlignment bytes): a slice's loops then store whole lines
// where a child's lanes start on a multiple of 16, as most do, not two halves of two lines.
inline constexpr std::size_t kPlaneAlignment = 64;
struct AlignedDelete {
  void operator()(void* p) const { ::operator delete[](p, std::align_val_t{kPlaneAlignment}); }
};
template <typename T>
using AlignedArray = std::unique_ptr<T[], AlignedDelete>;
template <typename T>
AlignedArray<T> allocate_aligned(std::size_t n) {
  return AlignedArray<T>(static_cast<T*>(::operator new[](n * sizeof(T), std::align_val_t{kPlaneAlignment})));
}

class FaceBatch {
 public:
  explicit FaceBatch(int size = 0) : size_(size) {}

  int size() const { return size_; }
  std::size_t count() const { return count_; }
  int planes() const { return size_ * 3; }
  // Plane p = corner*3 + axis holds that coordinate of every face in the batch.
  float* plane(int p) { return data_.get() + static_cast<std::size_t>(p) * stride_; }
  const float* plane(int p) const { return data_.get() + static_cast<std::size_t>(p) * stride_; }
  std::size_t plane_stride() const { return stride_; }  // plane(p + 1) - plane(p)

  // Per face: which rule made it (an index into Subdivision::rules, or kStartShape), and which
  // face of the start shape it descends from. Neither plane is written where the faces were made
  // without origins (FaceAttributes::origins): rule_of() then tells each face's rule.
  std::uint32_t* rule() { return attribute(kRule); }
  const std::uint32_t* rule() const { return attribute(kRule); }
  std::uint32_t rule_of(std::size_t lane) const { return value_of(kRule, lane); }
  std::uint32_t* root() { return attribute(kRoot); }
  const std::uint32_t* root() const { return attribute(kRoot); }
  // Kept up to date only where Subdivision::attributes says a rule uses them: where the face goes
  // next (kBySize, kKept or a rule), its material (an index into Subdivision::materials), its
  // position among its parent's face statements, and the hash of its path from the start shape
  // (the seed, the root, the child indices), which `random` reads.
  std::uint32_t* target() { return attribute(kTarget); }
  const std::uint32_t* target() const { return attribute(kTarget); }
  std::uint32_t* material() { return attribute(kMaterial); }
  const std::uint32_t* material() const { return attribute(kMaterial); }
  std::uint32_t* index() { return attribute(kIndex); }
  const std::uint32_t* index() const { return attribute(kIndex); }
  std::uint64_t* path() { return paths_.get(); }
  const std::uint64_t* path() const { return paths_.get(); }
  // The generation each face was made in (0: the start shape), kept up to date where a face may
  // outlive its generation (FaceAttributes::generations, and a facade's placed panels). Where
  // keeps_generations() is false, every face is of the generation of the level it is in. Where
  // every face was made in one generation, as most of a level's are, the batch records it once
  // and writes the plane only when a face of another joins (generation_of).
  std::uint32_t* generation_made() { return attribute(kGenerationMade); }
  const std::uint32_t* generation_made() const { return attribute(kGenerationMade); }
  std::uint32_t generation_of(std::size_t lane) const { return value_of(kGenerationMade, lane); }
  bool keeps_generations() const { return keeps_generations_; }
  // The generation face `lane` was made in, where this batch is of `generation`.
  std::uint32_t generation_made_in(std::size_t lane, int generation) const {
    return keeps_generations_ ? generation_of(lane) : static_cast<std::uint32_t>(generation);
  }
  void keep_generations(bool kept) { keeps_generations_ = kept; }

  // Keeps the faces; grows geometrically and never shrinks, since fresh pages are slow to touch.
  void reserve(std::size_t faces);
  void append(const LooseFace& face);
  // Copies faces [begin, begin+count) of another batch of the same size onto the end.
  void append(const FaceBatch& from, std::size_t begin, std::size_t count);
  // Copies faces begin+lanes[0], begin+lanes[1], ... (count of them) onto the end, with the
  // attributes `kept` names (FaceAttributes::origins: their rule and root): a slice's faces that
  // one rule takes, gathered so that the rule runs over contiguous lanes. The planes of the others
  // are left unwritten for those faces.
  void gather(const FaceBatch& from, std::size_t begin, const std::uint32_t* lanes, std::size_t count,
              const FaceAttributes& kept);
  // Copies faces [begin, begin+split.count()) of another batch onto the end in two runs, those
  // `split` takes and then the rest, each in the faces' order, with the attributes `kept` names,
  // as gather() does: a guard's partition of the faces on offer, in one pass over each plane.
  void partition(const FaceBatch& from, std::size_t begin, const LaneSplit& split, const FaceAttributes& kept);
  // Marks `count` more lanes as filled, after a writer put them at count()..count()+count-1,
  // every attribute plane included.
  void grow(std::size_t count) {
    for (Attribute a : kRecordable) spell_out(a);
    count_ += count;
  }
  // Marks as filled the children a rule made of `parents` faces in generation `made_in`,
  // `children` of them each, which a writer put child by child (child k of parent i at lane
  // count() + k*parents + i), and gives each the rule and its parent's root from `roots`. Without
  // `roots` (FaceAttributes::origins) the batch records `rule` once, where all its faces are of
  // that one rule.
  void grow_children(std::size_t children, std::size_t parents, std::uint32_t rule, const std::uint32_t* roots,
                     std::uint32_t made_in);
  void clear() {
    count_ = 0;
    same_ = {};
  }

 private:
  int size_;
  std::size_t count_ = 0;
  std::size_t capacity_ = 0;
  std::size_t stride_ = 0;  // floats from one plane to the next
  AlignedArray<float> data_;
  bool keeps_generations_ = false;
  enum Attribute { kRule, kRoot, kTarget, kMaterial, kIndex, kGenerationMade, kAttributes };
  std::uint32_t* attribute(Attribute a) { return attributes_.get() + a * stride_; }
  const std::uint32_t* attribute(Attribute a) const { return attributes_.get() + a * stride_; }
  // The attributes a batch may hold as one value for all its faces rather than plane by lane.
  static constexpr std::array<Attribute, 2> kRecordable{kRule, kGenerationMade};
  std::array<std::optional<std::uint32_t>, kAttributes> same_;  // by attribute: every face's, where recorded
  std::uint32_t value_of(Attribute a, std::size_t lane) const { return same_[a] ? *same_[a] : attribute(a)[lane]; }
  // Writes a recorded value into the plane's lanes, before faces with other values join.
  void spell_out(Attribute a);
  // Gives the `count` lanes after count() the value `v` of `a`: recorded, where every face has it.
  void give(Attribute a, std::uint32_t v, std::size_t count);
  // Before `count` faces of `from` are copied onto the end: its recorded values given to them,
  // the others spelled out here, so the copy need only move the planes `from` writes.
  void take_recorded(const FaceBatch& from, std::size_t count);
  AlignedArray<std::uint32_t> attributes_;  // kAttributes planes, stride_ apart
  template <typename Fn>
  void each_kept_plane(const FaceBatch& from, const FaceAttributes& kept, Fn fn);
  AlignedArray<std::uint64_t> paths_;
};

// One face outside a batch, with its attributes: a unit of work handed between stages.
struct LooseFace {
  Face corners;
  std::uint32_t rule = kStartShape;
  std::uint32_t root = 0;
  std::uint32_t target = kBySize;
  std::uint32_t material = kNoMaterial;
  std::uint32_t index = 0;
  std::uint64_t path = 0;
  std::uint32_t generation_made = 0;  // its generation of making
};

// The faces of one generation, one batch per size.
class Level {
 public:
  Level();
  FaceBatch& operator[](int size) { return batches_[size]; }
  const FaceBatch& operator[](int size) const { return batches_[size]; }
  std::size_t face_count() const;
  void clear();  // of faces: what its batches keep stays
  void keep_generations(bool kept);

 private:
  std::array<FaceBatch, kMaxFaceSize + 1> batches_;
};

}  // namespace anygeo
