// A progress bar on stderr for long runs: faces of the last generation done, of the predicted
// total (exact, or "about" an estimate that the run refines where guards decide the count), with
// the rate and the time left. Drawn only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdint>

#include "api/anygeo.hpp"

namespace anygeo::cli {

class Progress {
 public:
  Progress(Count total, bool exact, bool enabled);
  void update(std::uint64_t done, std::uint64_t total);
  void finish();

 private:
  void draw();
  std::uint64_t done_ = 0;
  Count total_;
  bool exact_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

// Whether stderr is a terminal, where a progress bar belongs.
bool stderr_is_terminal();

}  // namespace anygeo::cli
