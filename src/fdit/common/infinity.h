#pragma once

#include <limits>

namespace fdit {

// No solution yet, no bound, an unreachable cost.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace fdit
