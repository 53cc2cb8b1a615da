#pragma once

#include "fdit/validity/box_world.h"
#include "fdit/validity/motion_checker.h"

namespace fdit::validity {

// Exact motion validation in a box world: the segment is tested against every box with the slab
// method, so an accepted motion touches no obstacle anywhere — not only at sampled states. A
// path of such motions is valid at any resolution.
class BoxMotionChecker final : public MotionChecker {
 public:
  BoxMotionChecker(const BoxWorld& world, double resolution)
      : MotionChecker(resolution), world_(world) {}

  // Tests only b as a single state (the segment test covers the rest).
  bool isValid(const double* a, const double* b, std::uint64_t* state_checks) const override;

 private:
  const BoxWorld& world_;
};

}  // namespace fdit::validity
