// A sink in front of another that moves faces into the world: each face is mapped by the
// placement of its root (the start face it descends from), its corners reversed where the
// placement mirrors, and its rule, root and material renumbered into the caller's tables. Only faces of
// one generation pass, relabelled: a facade feeds panels of several generations into one file. Each
// keeps its own generation (FaceBatch::generation_made), for colouring by generation.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/placement.hpp"
#include "runtime/sink.hpp"

namespace anygeo {

struct Renumbering {
  std::uint32_t rule_offset = 0;  // added to every rule but kStartShape
  std::int64_t root = -1;         // every face's root becomes this; -1 keeps it
  // By the panel's material index, the caller's. Null: the caller keeps no materials; empty: the
  // panel has none, and its faces (whose material plane is not kept) get none.
  const std::vector<std::uint32_t>* materials = nullptr;
};

class PlacingSink final : public Sink {
 public:
  // `placements` is indexed by root; `downstream` and `placements` must outlive the sink.
  PlacingSink(Sink& downstream, const std::vector<Placement>& placements, int generation, int relabelled,
              Renumbering renumbering);
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  void level_done(int generation) override {
    if (generation == generation_) downstream_.level_done(relabelled_);
  }
  void unit_done() override { downstream_.unit_done(); }
  std::unique_ptr<Sink> fork() override;
  void sequence(Sink& part) override { downstream_.sequence(*inner(part)); }
  void finish(Sink& part) override { downstream_.finish(*inner(part)); }
  void join(Sink& part) override { downstream_.join(*inner(part)); }

 private:
  PlacingSink(std::unique_ptr<Sink> owned, const PlacingSink& like);
  static Sink* inner(Sink& part) { return static_cast<PlacingSink&>(part).owned_.get(); }

  std::unique_ptr<Sink> owned_;  // a forked part of the downstream sink, for parts
  Sink& downstream_;
  const std::vector<Placement>& placements_;
  int generation_, relabelled_;
  Renumbering renumbering_;
  std::array<std::unique_ptr<FaceBatch>, kMaxFaceSize + 1> moved_;  // reused, as fresh pages are slow
};

}  // namespace anygeo
