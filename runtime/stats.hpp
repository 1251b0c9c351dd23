// `--stats`: per generation, faces by size, corners, the seed's cumulative node count (allNodes)
// and the seed's getMinMaxValues (area, perimeter, jaggedness = perimeter / area), reduced as
// the faces stream past, in parts that combine exactly (runtime/seed_fold.hpp).
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/seed_fold.hpp"
#include "runtime/sink.hpp"
#include "runtime/stage_runner.hpp"

namespace anygeo {

// The six running extremes as folds, from which GenerationStats' figures are read: what parts of
// a run split across machines combine by, exactly.
struct SeedFolds {
  SeedFold<false> min_area, min_perimeter, min_jaggedness;
  SeedFold<true> max_area, max_perimeter, max_jaggedness;
  SeedFolds() = default;
  explicit SeedFolds(const StatsFolds& folds);
  StatsFolds state() const;
  // This fold followed by `later`'s.
  void append(const SeedFolds& later);
};

// The statistics of a run whose faces were `earlier`'s and then `later`'s (parts of a split run,
// in order): counts, allNodes and times added, extremes folded on. The same generations, or
// std::invalid_argument.
void append_stats(std::vector<GenerationStats>& earlier, const std::vector<GenerationStats>& later);

class StatsSink final : public Sink {
 public:
  StatsSink(const Subdivision& subdivision, int generations, bool measure_geometry = true);
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;
  void replaced(int generation, std::uint64_t nodes) override {
    generations_[generation].nodes_made += nodes;
    generations_[generation].touched = true;
  }
  void level_done(int) override { close_level(); }
  bool takes_sizes_interleaved() const override { return true; }
  void unit_done() override { close_level(); }
  std::unique_ptr<Sink> fork() override;
  void join(Sink& sink) override;

  // The statistics of everything joined, with allNodes and the given times filled in.
  std::vector<GenerationStats> results(const std::vector<double>& seconds_per_generation) const;

 private:
  struct Reduction {
    std::array<std::uint64_t, kMaxFaceSize + 1> faces_by_size{};
    SeedFolds folds;
    std::vector<std::uint64_t> non_finite_by_rule;
    std::uint64_t nodes_made = 0;  // by replacing this generation's faces
    bool touched = false;          // by any face or node: a part has faces of a few generations
  };
  const Subdivision& subdivision_;
  bool measure_geometry_;
  Reduction empty_;  // what a generation's reduction starts as
  std::vector<Reduction> generations_;
  // The level being consumed: its extremes size by size, appended in the sizes' order when it is
  // done, so that they are the level's in batch order however its sizes came.
  int open_generation_ = -1;
  std::array<SeedFolds, kMaxFaceSize + 1> open_;
  std::bitset<kMaxFaceSize + 1> open_sizes_;
  void append_open_level(SeedFolds& folds) const;  // the open level's folds, in the sizes' order
  void close_level();
  std::vector<float> area_, perimeter_, jaggedness_;
  std::vector<std::uint8_t> bad_;
};

}  // namespace anygeo
