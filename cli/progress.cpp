#include "cli/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace anygeo::cli {

// Redrawing more often than this costs time and shows nothing new.
constexpr std::chrono::milliseconds kRedrawInterval{100};
constexpr int kBarWidth = 30;

bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

Progress::Progress(Count total, bool exact, bool enabled)
    : total_(total),
      exact_(exact),
      enabled_(enabled && total > 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(std::uint64_t done, std::uint64_t total) {
  done_ = done;
  total_ = total;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  draw();
}

void Progress::draw() {
  const double fraction = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? done_ / seconds : 0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string left = "--";
  if (rate > 0)
    left = fmt::format("{}{:.1f} s left", exact_ ? "" : "about ", (static_cast<double>(total_) - done_) / rate);
  fmt::print(stderr, "\r[{}{}] {:5.1f}%  {} / {}{} faces  {:.0f} M faces/s  {}   ", std::string(filled, '#'),
             std::string(kBarWidth - filled, '-'), fraction * 100, to_string(done_, true), exact_ ? "" : "about ",
             to_string(total_, true), rate / 1e6, left);
  std::fflush(stderr);
  drawn_ = true;
}

// The last count delivered is the whole: an estimate ends where the run did, as a count.
void Progress::finish() {
  if (!drawn_) return;
  total_ = done_;
  exact_ = true;
  draw();
  fmt::print(stderr, "\n");
}

}  // namespace anygeo::cli
