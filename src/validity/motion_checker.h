#pragma once

#include <cstdint>
#include <vector>

#include "validity/state_checker.h"

namespace fdit {

// Discrete motion validation at an absolute resolution: a straight segment a→b is valid when
// b and every state at most `resolution` apart along it are valid. States are tested coarse to
// fine (bisection order), so a blocked segment is usually rejected after a few checks.
class MotionChecker {
 public:
  MotionChecker(const StateChecker& states, double resolution);

  double resolution() const { return resolution_; }
  const StateChecker& states() const { return states_; }

  // `a` is assumed valid (it is already in the tree). Adds the states tested to *checks.
  bool isValid(const double* a, const double* b, std::uint64_t* checks) const;
  // Number of segments a→b is cut into; the segment needs segments() state checks at most.
  std::uint64_t segments(const double* a, const double* b) const;

 private:
  const StateChecker& states_;
  double resolution_;
  mutable std::vector<double> scratch_;
};

}  // namespace fdit
