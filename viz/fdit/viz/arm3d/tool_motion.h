#pragma once

// How the tool point moves when the joints do: what turns a joint-space force into an arrow
// in the workspace. Finite differences of the forward kinematics (robot::RobotChecker), never
// an approximation of the arm's geometry.

#include <Eigen/Core>
#include <vector>

#include "fdit/robot/robot_checker.h"

namespace fdit::viz {

// The tool point's velocity for a joint-space motion along `direction` (any length) at `q`:
// J(q) · direction, by central differences of endEffector() with a joint step of `h` along
// the unit direction, times |direction|. Zero for a zero direction.
Eigen::Vector3d toolVelocity(const robot::RobotChecker& checker, const std::vector<double>& q,
                             const std::vector<double>& direction, double h = 1e-5);

}  // namespace fdit::viz
