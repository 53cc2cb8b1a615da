#pragma once

#include <cmath>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/validity/discrete_motion.h"
#include "fdit/validity/state_checker.h"

namespace fdit {

// Whether a path is collision-free when every segment is checked at resolution/10, and whether
// it really starts at the start and ends in the goal region.
inline bool pathIsValid(const scene::Scene& scene, const validity::StateChecker& checker,
                        const std::vector<std::vector<double>>& path) {
  if (path.size() < 2) return false;
  double d0 = 0, d1 = 0;
  for (std::size_t a = 0; a < scene.dimension; ++a) {
    d0 += std::pow(path.front()[a] - scene.start[a], 2);
    d1 += std::pow(path.back()[a] - scene.goal[a], 2);
  }
  if (std::sqrt(d0) > 1e-9 || std::sqrt(d1) > scene.goal_tolerance) return false;
  const validity::DiscreteMotionChecker fine(checker, scene.resolution / 10);
  if (!checker.isValid(path.front().data())) return false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!fine.isValid(path[i - 1].data(), path[i].data(), nullptr)) return false;
  }
  return true;
}

inline double pathLength(const std::vector<std::vector<double>>& path) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d2 = 0;
    for (std::size_t a = 0; a < path[i].size(); ++a) d2 += std::pow(path[i][a] - path[i - 1][a], 2);
    total += std::sqrt(d2);
  }
  return total;
}

}  // namespace fdit
