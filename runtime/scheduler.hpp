// Runs a subdivision for N generations depth-first over slices: a slice of faces is expanded
// into the next generation, and that generation is drained as soon as it holds full vectors, so
// memory stays bounded by (generations x slice x children) whatever N is, and the buffers stay
// hot in cache. Every generation's faces pass through the sink exactly once.
#pragma once

#include <vector>

#include "compiler/bytecode.hpp"
#include "runtime/batch.hpp"
#include "runtime/expander.hpp"

namespace anygeo {

// Faces of a size that has no rule: carried into the next generation unchanged (the default),
// or dropped, as the seed's sketch does.
enum class Unmatched { keep, drop };

class FaceSink {
 public:
  virtual ~FaceSink() = default;
  // Faces [begin, begin+count) of `batch` belong to `generation`; they stay valid only during the call.
  virtual void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) = 0;
};

struct RunOptions {
  int generations = 0;
  Unmatched unmatched = Unmatched::keep;
};

class Scheduler {
 public:
  Scheduler(const Subdivision& subdivision, Expander& expander, RunOptions options);
  void run(FaceSink& sink);
  // Seconds spent making each generation (index g: expanding generation g-1 into g).
  const std::vector<double>& seconds_per_generation() const { return seconds_; }

 private:
  void drain(int generation, bool final);
  void advance(const FaceBatch& batch, std::size_t begin, std::size_t count, Level& next);

  const Subdivision& subdivision_;
  Expander& expander_;
  RunOptions options_;
  std::vector<Level> levels_;
  std::vector<double> seconds_;
  FaceSink* sink_ = nullptr;
};

}  // namespace anygeo
