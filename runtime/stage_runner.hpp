// Expands the subtree of one face for a few generations, breadth first: the step that both the
// serial part of a run and its parallel tasks are made of. Its levels are reused from face to
// face, so after the first few faces it touches no fresh memory.
#pragma once

#include <memory>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/batch.hpp"
#include "runtime/dispatch.hpp"
#include "runtime/expander.hpp"
#include "runtime/sink.hpp"

namespace anygeo {

class StageRunner {
 public:
  // `attributes`: those the run keeps up to date (the subdivision's, with the scheduler's word on
  // FaceAttributes::generations).
  StageRunner(const Subdivision& subdivision, const FaceAttributes& attributes, std::unique_ptr<Expander> expander,
              Unmatched unmatched, int generations);

  // Puts `root` (a face of generation `from`) through generations from+1 .. to. Passes generations
  // from .. to-1 to the sink, and generation `to` too when `consume_last`; leaves generation `to`
  // in last(), except where the sink took it as made (Sink::takes_sizes_interleaved), which
  // leaves last() empty. Within a generation, faces come in batch order: by size, then as made
  // (rule by rule, where faces choose among rules). Returns how many faces generation `to` has.
  std::uint64_t run(const LooseFace& root, int from, int to, Sink& sink, bool consume_last);
  const Level& last() const { return *current_; }
  // Seconds spent making each generation, summed over every run of this runner.
  const std::vector<double>& seconds() const { return seconds_; }

 private:
  std::unique_ptr<Expander> expander_;
  Dispatcher dispatcher_;
  int last_;  // the run's last generation
  Level a_, b_;
  Level* current_ = &a_;
  std::vector<double> seconds_;
};

void consume_level(int generation, const Level& level, Sink& sink);

}  // namespace anygeo
