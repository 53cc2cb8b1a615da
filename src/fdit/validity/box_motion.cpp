#include "fdit/validity/box_motion.h"

namespace fdit::validity {

bool BoxMotionChecker::isValid(const double* a, const double* b,
                               std::uint64_t* state_checks) const {
  if (state_checks) ++*state_checks;
  return world_.isValid(b) && world_.segmentIsFree(a, b);
}

}  // namespace fdit::validity
