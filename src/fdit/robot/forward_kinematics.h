#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "fdit/robot/robot_model.h"

namespace fdit::robot {

// One pose per link, indexed like RobotModel::links(), in the root link's frame (which robot
// scenes place at the world origin).
using LinkPoses = std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>>;

// Forward kinematics at q (model.dof() joint values); reuses `poses`' storage.
void forwardKinematics(const RobotModel& model, const double* q, LinkPoses& poses);
LinkPoses forwardKinematics(const RobotModel& model, const double* q);

}  // namespace fdit::robot
