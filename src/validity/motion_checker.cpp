#include "validity/motion_checker.h"

#include <cmath>
#include <stdexcept>

namespace fdit {

MotionChecker::MotionChecker(const StateChecker& states, double resolution)
    : states_(states), resolution_(resolution), scratch_(states.dimension()) {
  if (!(resolution > 0)) throw std::invalid_argument("MotionChecker: resolution must be positive");
}

std::uint64_t MotionChecker::segments(const double* a, const double* b) const {
  double d2 = 0;
  for (std::size_t i = 0; i < scratch_.size(); ++i) d2 += (b[i] - a[i]) * (b[i] - a[i]);
  return std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(std::sqrt(d2) / resolution_)));
}

bool MotionChecker::isValid(const double* a, const double* b, std::uint64_t* checks) const {
  const std::size_t n = scratch_.size();
  std::uint64_t tested = 1;
  if (!states_.isValid(b)) {
    if (checks) *checks += tested;
    return false;
  }
  const std::uint64_t m = segments(a, b);
  // Interior states j/m (j = 1..m-1), coarse to fine: j = odd multiples of step, step halving.
  std::uint64_t step = 1;
  while (step * 2 < m) step *= 2;
  bool valid = true;
  for (; valid && step >= 1; step /= 2) {
    for (std::uint64_t j = step; j < m; j += 2 * step) {
      const double t = static_cast<double>(j) / static_cast<double>(m);
      for (std::size_t i = 0; i < n; ++i) scratch_[i] = a[i] + t * (b[i] - a[i]);
      ++tested;
      if (!states_.isValid(scratch_.data())) {
        valid = false;
        break;
      }
    }
  }
  if (checks) *checks += tested;
  return valid;
}

}  // namespace fdit
