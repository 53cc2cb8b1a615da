#pragma once

#include <vector>

#include "fdit/validity/motion_checker.h"
#include "fdit/validity/state_checker.h"

namespace fdit::validity {

// A motion is valid when b and every state at most `resolution` apart along it are valid.
// States are tested coarse to fine (bisection order), so a blocked motion is usually rejected
// after a few tests. Works for any StateChecker (the robot's FCL model); it can step over an
// obstacle thinner than the resolution, or clip a corner by less than one step. A check still
// running when its deadline passes (watch()) reports the motion invalid.
class DiscreteMotionChecker final : public MotionChecker {
 public:
  DiscreteMotionChecker(const StateChecker& states, double resolution);

  bool isValid(const double* a, const double* b, std::uint64_t* state_checks) const override;

 private:
  const StateChecker& states_;
  mutable std::vector<double> scratch_;  // one planner thread per checker
};

}  // namespace fdit::validity
