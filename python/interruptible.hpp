// Waiting on the library's work without leaving Ctrl+C unanswered. Python runs signal handlers only
// on its main thread, between bytecodes; a thread inside C++ for seconds would hold a Ctrl+C until
// the run ends. So the work runs with the GIL released, on a thread of its own, while the caller
// takes the GIL back every few milliseconds to let Python see a signal: the run is then cancelled
// through the library's flag, and KeyboardInterrupt raised once it has stopped.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

namespace anygeo::python {

// Short enough that Ctrl+C feels immediate, long enough that taking the GIL costs nothing.
inline constexpr std::chrono::milliseconds kSignalPoll{20};

// Waits, the GIL released, until ready(timeout) says so; false when a signal handler raised
// (Python's error indicator is then set).
template <typename Ready>
bool wait_interruptibly(Ready&& ready) {
  for (;;) {
    {
      pybind11::gil_scoped_release release;
      if (ready(kSignalPoll)) return true;
    }
    if (PyErr_CheckSignals() != 0) return false;
  }
}

template <typename Work>
auto interruptible(std::atomic<bool>& cancel, Work&& work) {
  std::packaged_task<decltype(work())()> task(std::forward<Work>(work));
  auto result = task.get_future();
  std::thread worker(std::move(task));
  const bool finished =
      wait_interruptibly([&](auto timeout) { return result.wait_for(timeout) == std::future_status::ready; });
  {
    pybind11::gil_scoped_release release;
    if (!finished) cancel = true;
    worker.join();
  }
  if (!finished) throw pybind11::error_already_set();
  return result.get();
}

}  // namespace anygeo::python
