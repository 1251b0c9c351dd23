// Runs a subdivision for N generations in bounded memory, on as many threads as asked, with
// output that does not depend on the thread count or the task size.
//
// The generations are cut into stages of `stage_depth` generations, counted back from the last.
// A face at the start of the last stage is a unit of work: its subtree is expanded breadth first
// on its own, in a few hundred kilobytes that stay in cache. A serial generator walks the stages
// above depth-first (so memory stays bounded by stages x stage size whatever N is) and hands out
// units, a task's worth at a time, to a oneTBB pipeline; the tasks run in parallel and their
// results are joined in unit order. Every generation's faces thus reach the sink in one order,
// fixed by the rules alone.
//
// A run split across machines (RunOptions::part) does the K-th of N contiguous slices of the
// units, numbered in that order. The generator still walks every stage above (a few thousandths of
// the work), and what it makes on the way to a unit goes with that unit's part (what it makes after
// the last unit, with the last part): every face of every generation is in exactly one part.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "api/anygeo.hpp"
#include "program/bytecode.hpp"
#include "runtime/expander.hpp"
#include "runtime/face_counts.hpp"
#include "runtime/sink.hpp"
#include "runtime/stage_runner.hpp"

namespace anygeo {

// Units whose last stage makes at least this many faces (33,560 for Subdivision 43): big enough
// that most vectors are full and a task outweighs its scheduling, small enough that a stage's
// levels (about 1.5 MB) stay in cache. 2,048 (5,752 faces) ran about a quarter slower here.
inline constexpr std::uint64_t kUnitFaces = 8192;
// Rules that barely grow would otherwise ask for very deep stages.
inline constexpr int kMaxStageDepth = 16;

struct RunOptions {
  int generations = 0;
  Unmatched unmatched = Unmatched::keep;
  int threads = 1;         // 0: all cores
  int units_per_task = 1;  // how many units one pipeline task expands
  // Read between units: once set, no new unit starts, and the run ends within a task's time.
  const std::atomic<bool>* cancel = nullptr;
  RunPart part{};  // the whole run
  // What `random` draws from: start face i has path root_path(seed, i), so a run is one of a
  // family of 2^64 that a seed names.
  std::uint64_t seed = 0;
};

using ExpanderFactory = std::function<std::unique_ptr<Expander>()>;

// The generations, 0 .. this, whose counts a scheduler reads: the run's, and as deep as a stage may go.
inline int scheduled_generations(int generations) {
  return generations > kMaxStageDepth ? generations : kMaxStageDepth;
}

class Scheduler {
 public:
  // `counts`: predict_counts() of the subdivision through scheduled_generations(), predicted
  // once by the run's plan (means are not read).
  Scheduler(const Subdivision& subdivision, ExpanderFactory make_expander, RunOptions options,
            const std::vector<PredictedCounts>& counts);
  ~Scheduler();

  // `progress`, if given, is called from the joining thread with the faces of the last
  // generation delivered so far, and the share of the run's units of work (of the part's, for a
  // part) that made them, in (0, 1]. Where the counts are bounds, the faces the run will deliver
  // are about delivered / share. False when the run was cancelled: the sink then holds part of it.
  using Progress = std::function<void(std::uint64_t delivered, double share)>;
  bool run(Sink& sink, const Progress& progress = {});

  int stage_depth() const { return stage_depth_; }
  // The units of this run's part, of all the run's units (the faces of the unit generation).
  const PartSlice& slice() const { return slice_; }
  // Seconds of work (summed over threads) spent making each generation.
  std::vector<double> seconds_per_generation() const;

 private:
  struct Frame;
  struct Task;
  class Pipeline;
  bool next_unit(LooseFace& unit, Sink& prefix);
  bool walk(LooseFace& unit, Sink& prefix);
  double walked_share() const;
  void weigh(Frame& frame) const;
  StageRunner* take_worker();
  int next_boundary(int generation) const;

  const Subdivision& subdivision_;
  ExpanderFactory make_expander_;
  RunOptions options_;
  FaceAttributes attributes_;  // those the run keeps up to date
  int stage_depth_ = 1;
  int unit_generation_ = 0;
  PartSlice slice_;
  std::uint64_t walked_ = 0;  // units the generator has reached in this run
  std::unique_ptr<StageRunner> generator_;
  std::vector<std::unique_ptr<Frame>> frames_;
  std::vector<std::vector<double>> subtree_bounds_;  // made for the first run that reports progress
  std::size_t depth_ = 0;                            // frames in use
  std::mutex workers_mutex_;
  std::vector<std::unique_ptr<StageRunner>> workers_;  // every worker made, for the timings
  std::vector<StageRunner*> idle_workers_;             // those free for the next run
};

}  // namespace anygeo
