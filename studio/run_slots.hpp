// The slots that live runs, exports and contact sheets take: two, as each uses every core and a
// third would only wait for them, and a bound on how much may wait for one. Past it, or after
// kMaxSlotWait, the studio answers 503 at once rather than queue work whose answer nobody will
// see in time; the page says so and the next edit asks again.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <semaphore>
#include <string>

#include "studio/workspace.hpp"

namespace anygeo::studio {

inline constexpr int kRunSlots = 2;
inline constexpr std::chrono::seconds kMaxSlotWait{30};
// Room for eight tabs' live run and export each: more waiting would answer after the author moved on.
inline constexpr int kWaitingLimit = 16;

// The 503 of a studio too busy to take more, which a live run answers as HTTP, not in its mesh.
class StudioBusy : public Refusal {
 public:
  explicit StudioBusy(const std::string& message) : Refusal(503, message) {}
};

class RunSlots {
 public:
  // At most `waiting_limit` requests wait for a slot at once.
  explicit RunSlots(int waiting_limit);

  class Held {
   public:
    explicit Held(RunSlots& slots) : slots_(&slots) {}
    Held(Held&& other) noexcept : slots_(other.slots_) { other.slots_ = nullptr; }
    Held(const Held&) = delete;
    Held& operator=(const Held&) = delete;
    Held& operator=(Held&&) = delete;
    ~Held();

   private:
    RunSlots* slots_;
  };

  // A slot once one is free; nothing when `cancel` is set first (a newer run, a client gone).
  // Throws StudioBusy when `waiting_limit` requests already wait, or none frees in kMaxSlotWait.
  std::optional<Held> take(const std::atomic<bool>& cancel);

 private:
  std::counting_semaphore<kRunSlots> free_{kRunSlots};
  std::mutex mutex_;
  int waiting_ = 0;
  int waiting_limit_;
};

}  // namespace anygeo::studio
