// Which rule takes each face of a batch. A face offered a chain of rules (its size's, or its
// label's one rule) goes to the first whose guard holds; one no rule takes is unmatched. Faces
// are never dispatched one by one: a batch's faces are partitioned by where they go, and each part
// is gathered into contiguous lanes (stream compaction) and expanded as a whole, in full slices.
// A batch that one rule takes whole, as every batch of a file without choices is, runs in place.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/batch.hpp"
#include "runtime/expander.hpp"
#include "runtime/lane_split.hpp"
#include "runtime/sink.hpp"
#include "runtime/vm.hpp"

namespace anygeo {

class Dispatcher {
 public:
  Dispatcher(const Subdivision& subdivision, const FaceAttributes& attributes, Expander& expander, Unmatched unmatched);

  // Makes the next generation of faces [begin, begin+count) of `batch` in `next`, slice by slice:
  // a rule's children, rule after rule, each rule's in the order of the faces it took. Where it
  // is the run's last, no rule runs on it again: its faces get no labels and no paths. With
  // `made`, which takes sizes interleaved, each slice's new faces go to it as they are made, and
  // are then dropped from `next`: the next slice's are written over them, on lines still in cache
  // (a level of 30,000 faces and more outgrows the core's L2).
  void advance(const FaceBatch& batch, std::size_t begin, std::size_t count, int generation, bool last, Level& next,
               Sink* made = nullptr);
  // The seed's allNodes gained by the faces advanced since the last call: each rule's nodes per
  // application for the faces it took, a carried face's corners.
  std::uint64_t take_nodes() { return std::exchange(nodes_, 0); }
  // The faces handed to `made` since the last call.
  std::uint64_t take_made() { return std::exchange(handed_on_, 0); }

 private:
  void route(std::uint32_t target, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
             Level& next);
  void offer(const std::uint32_t* chain, std::size_t length, const FaceBatch* in, std::size_t begin, std::size_t count,
             int generation, Level& next);
  void expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
              Level& next);
  void carry(const FaceBatch& in, std::size_t begin, std::size_t count, Level& next);
  void hand_on(FaceBatch& batch);
  // The rules a face going to `target` is offered, in order: none for kKept, which is carried;
  // `target` itself for a rule, so the span lives as long as it does.
  std::span<const std::uint32_t> chain_for(const std::uint32_t& target, int size) const;
  FaceAttributes moved(const std::uint32_t* chain, std::size_t length, bool first_guard_run) const;

  const Subdivision& subdivision_;
  Expander& expander_;
  Unmatched unmatched_;
  FaceAttributes gathered_;                  // the attribute planes kept up to date, which a gather copies
  FaceAttributes of_last_;                   // those a sink reads: the materials, the generations of making
  FaceAttributes of_made_;                   // those a sink taking faces as made reads: none
  const FaceAttributes* written_ = nullptr;  // those the generation being made needs
  Sink* made_ = nullptr;                     // where the generation being made goes as it is made
  int made_generation_ = 0;
  std::vector<std::vector<int>> child_sizes_;  // by rule: the sizes of its children
  struct Reads {
    FaceAttributes code, guard;  // of the faces beyond their corners
  };
  std::vector<Reads> reads_;    // by rule
  std::unique_ptr<Vm> guards_;  // guards are bytecode even where the expander is a hand kernel
  std::uint64_t nodes_ = 0;
  std::uint64_t handed_on_ = 0;
  // Reused, as fresh pages are slow: a target's faces gathered, and a guard's partition of the
  // faces on offer (those its rule takes, then the rest, which the chain's next rule is offered:
  // two, since the rest may be partitioned again).
  Level group_, parts_[2];
  std::vector<std::uint8_t> holds_;
  LaneSplit split_;
  std::vector<std::uint32_t> targets_;                   // the slice's distinct targets, in order of first face
  std::vector<std::vector<std::uint32_t>> group_lanes_;  // parallel to targets_
};

}  // namespace anygeo
