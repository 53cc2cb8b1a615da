#include "fdit/viz/arm3d/tool_motion.h"

#include <cmath>

#include "fdit/viz/arm3d/arm_figure.h"

namespace fdit::viz {

Eigen::Vector3d toolVelocity(const robot::RobotChecker& checker, const std::vector<double>& q,
                             const std::vector<double>& direction, double h) {
  double length = 0;
  for (double d : direction) length += d * d;
  length = std::sqrt(length);
  if (!(length > 0)) return Eigen::Vector3d::Zero();
  std::vector<double> ahead = q, behind = q;
  for (std::size_t i = 0; i < q.size(); ++i) {
    ahead[i] += h * direction[i] / length;
    behind[i] -= h * direction[i] / length;
  }
  const Eigen::Vector3d forward = endEffector(checker, ahead.data());
  const Eigen::Vector3d backward = endEffector(checker, behind.data());
  return (forward - backward) / (2 * h) * length;
}

}  // namespace fdit::viz
