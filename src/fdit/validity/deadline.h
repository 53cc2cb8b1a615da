#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

namespace fdit::validity {

// The moment long checks give up, shared by the run that sets it and the checkers that read it:
// a run's time limit then bounds one motion check too, however fine its resolution
// (README, "Limits"). Unset, it never passes.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  void set(Clock::time_point at) { at_.store(at.time_since_epoch().count()); }
  void clear() { at_.store(kNever); }
  bool passed() const {
    const auto at = at_.load(std::memory_order_relaxed);
    return at != kNever && Clock::now().time_since_epoch().count() >= at;
  }

 private:
  static constexpr Clock::rep kNever = std::numeric_limits<Clock::rep>::max();
  std::atomic<Clock::rep> at_{kNever};
};

}  // namespace fdit::validity
