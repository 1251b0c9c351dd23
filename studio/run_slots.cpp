#include "studio/run_slots.hpp"

#include <fmt/format.h>

namespace anygeo::studio {
namespace {

// How often a waiting request looks whether it is still wanted.
constexpr std::chrono::milliseconds kCancelPoll{20};

}  // namespace

RunSlots::RunSlots(int waiting_limit) : waiting_limit_(waiting_limit) {}

RunSlots::Held::~Held() {
  if (slots_) slots_->free_.release();
}

std::optional<RunSlots::Held> RunSlots::take(const std::atomic<bool>& cancel) {
  if (free_.try_acquire()) return Held(*this);
  {
    std::lock_guard lock(mutex_);
    if (waiting_ >= waiting_limit_)
      throw StudioBusy(
          fmt::format("the studio is busy: {} runs and exports are being made and {} wait; "
                      "try again in a moment",
                      kRunSlots, waiting_));
    ++waiting_;
  }
  struct Waiting {
    RunSlots& slots;
    ~Waiting() {
      std::lock_guard lock(slots.mutex_);
      --slots.waiting_;
    }
  } const waiting{*this};
  const auto give_up = std::chrono::steady_clock::now() + kMaxSlotWait;
  while (!free_.try_acquire_for(kCancelPoll)) {
    if (cancel.load()) return std::nullopt;
    if (std::chrono::steady_clock::now() > give_up)
      throw StudioBusy(
          fmt::format("the studio is busy: no run or export finished in {} s; try again", kMaxSlotWait.count()));
  }
  return Held(*this);
}

}  // namespace anygeo::studio
