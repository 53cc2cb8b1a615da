#pragma once

#include <cstdint>
#include <memory>

#include "fdit/validity/deadline.h"

namespace fdit::validity {

// Validation of straight motions a→b. `a` is assumed valid (it is already in a tree).
// Every checker also measures a segment in `segments()` — the number of states a discrete check
// at the scene's resolution tests — which is the unit of EIT*'s effort heuristic, whatever
// method decides validity.
class MotionChecker {
 public:
  explicit MotionChecker(double resolution);
  virtual ~MotionChecker() = default;

  double resolution() const { return resolution_; }
  std::uint64_t segments(const double* a, const double* b, std::size_t dimension) const;

  // Adds the single-state validity tests it made to *state_checks (when not null).
  virtual bool isValid(const double* a, const double* b, std::uint64_t* state_checks) const = 0;

  // A check still testing states when `deadline` passes gives up and reports the motion invalid
  // (it was not shown valid), so a run's time limit bounds each check.
  void watch(std::shared_ptr<const Deadline> deadline) { deadline_ = std::move(deadline); }

 protected:
  bool pastDeadline() const { return deadline_ && deadline_->passed(); }

 private:
  double resolution_;
  std::shared_ptr<const Deadline> deadline_;
};

}  // namespace fdit::validity
