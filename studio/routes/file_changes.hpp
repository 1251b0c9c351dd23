// What the watches (GET /api/watch) wait on. A save through the studio and the server's stop wake
// every waiting watch at once. An edit by another editor notifies nothing here, so a waiting watch
// also re-checks its file every kRecheck: unlike an inotify watch, that sees every change whatever
// the file system (a network mount), however the file was reached (a folder through a symlink) or
// written (replaced by a rename, created after the watch began), and on any platform.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>

namespace anygeo::studio {

class FileChanges {
 public:
  static constexpr auto kRecheck = std::chrono::milliseconds(100);

  // A file was saved through the studio.
  void notify();
  // Releases every waiting watch, and any later one at once: the server is stopping.
  void stop();
  // Until `changed` is true (asked at once, after each save and every kRecheck), stop() or `timeout`;
  // whether it changed. `changed` is asked without the lock held: it may read the file.
  bool wait(std::chrono::steady_clock::duration timeout, const std::function<bool()>& changed);

 private:
  std::mutex mutex_;
  std::condition_variable woken_;
  std::uint64_t saves_ = 0;
  bool stopped_ = false;
};

}  // namespace anygeo::studio
