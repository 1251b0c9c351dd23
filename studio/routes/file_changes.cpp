#include "studio/routes/file_changes.hpp"

#include <algorithm>

namespace anygeo::studio {

void FileChanges::notify() {
  {
    std::lock_guard lock(mutex_);
    ++saves_;
  }
  woken_.notify_all();
}

void FileChanges::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  woken_.notify_all();
}

bool FileChanges::wait(std::chrono::steady_clock::duration timeout, const std::function<bool()>& changed) {
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + timeout;
  std::unique_lock lock(mutex_);
  while (!stopped_) {
    // Counted before the file is read: a save after the read wakes the wait below, none is missed.
    const std::uint64_t seen = saves_;
    lock.unlock();
    const bool is_changed = changed();
    lock.lock();
    if (is_changed) return true;
    const auto now = Clock::now();
    if (now >= until) return false;
    woken_.wait_until(lock, std::min(until, now + kRecheck), [&] { return stopped_ || saves_ != seen; });
  }
  return false;
}

}  // namespace anygeo::studio
