#include "fdit/validity/motion_checker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdit::validity {

MotionChecker::MotionChecker(double resolution) : resolution_(resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("MotionChecker: resolution must be positive");
}

std::uint64_t MotionChecker::segments(const double* a, const double* b,
                                      std::size_t dimension) const {
  double d2 = 0;
  for (std::size_t i = 0; i < dimension; ++i) d2 += (b[i] - a[i]) * (b[i] - a[i]);
  return std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(std::sqrt(d2) / resolution_)));
}

}  // namespace fdit::validity
