#include "fdit/validity/discrete_motion.h"

namespace fdit::validity {

DiscreteMotionChecker::DiscreteMotionChecker(const StateChecker& states, double resolution)
    : MotionChecker(resolution), states_(states), scratch_(states.dimension()) {}

bool DiscreteMotionChecker::isValid(const double* a, const double* b,
                                    std::uint64_t* state_checks) const {
  const std::size_t n = scratch_.size();
  std::uint64_t tested = 1;
  bool valid = states_.isValid(b);
  const std::uint64_t m = valid ? segments(a, b, n) : 0;
  // Interior states j/m (j = 1..m-1), coarse to fine: j = odd multiples of step, step halving.
  std::uint64_t step = 1;
  while (step * 2 < m) step *= 2;
  for (; valid && step >= 1 && m > 1; step /= 2) {
    for (std::uint64_t j = step; j < m; j += 2 * step) {
      const double t = static_cast<double>(j) / static_cast<double>(m);
      for (std::size_t i = 0; i < n; ++i) scratch_[i] = a[i] + t * (b[i] - a[i]);
      ++tested;
      // The clock every 256 states: a fine resolution cannot outlast the run's time limit.
      if (!states_.isValid(scratch_.data()) || (tested % 256 == 0 && pastDeadline())) {
        valid = false;
        break;
      }
    }
  }
  if (state_checks) *state_checks += tested;
  return valid;
}

}  // namespace fdit::validity
