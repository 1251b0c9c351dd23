// `program.stream(...)` and `facade.stream(...)`: a run on a thread of its own, handing its mesh over in chunks through
// a queue of bounded length, so that a run too large to hold is held a chunk or two at a time: the run waits while the
// queue is full.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "api/anygeo.hpp"
#include "python/runnable.hpp"

namespace anygeo::python {

class MeshStream {
 public:
  // A run past its face limit is refused here, not in the thread.
  MeshStream(const Runnable& runnable, RunSettings settings, Weld weld, std::size_t chunk_faces);
  ~MeshStream();  // close()
  // The next chunk's arrays (python/arrays.hpp's dict), or None after the last; re-raises what
  // stopped the run. KeyboardInterrupt on Ctrl+C, which also closes the stream.
  pybind11::object next();
  // Cancels the run if it is still going, and waits for it to stop.
  void close();

 private:
  // Chunks waiting; two keep the run busy while Python takes one, and bound what is held.
  static constexpr std::size_t kQueued = 2;

  void deliver(MeshArrays&& chunk);

  std::atomic<bool> cancel_{false};
  Plan plan_;  // cancelled by cancel_
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<MeshArrays> queue_;
  bool done_ = false;    // the run has ended (finished, failed or cancelled)
  bool closed_ = false;  // no more chunks are wanted
  std::exception_ptr failure_;
  std::thread worker_;
};

}  // namespace anygeo::python
