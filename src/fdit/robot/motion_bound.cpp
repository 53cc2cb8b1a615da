#include "fdit/robot/motion_bound.h"

#include <algorithm>
#include <cmath>

namespace fdit::robot {

MotionBound motionBound(const RobotTask& task) {
  const RobotModel& model = task.model;
  const std::size_t n = model.links().size();
  // reach[l]: farthest collision point of link l or anything below it, from l's frame origin.
  std::vector<double> reach(n, 0.0);
  for (std::size_t l = 0; l < n; ++l) {
    for (const Primitive& p : model.links()[l].collision) reach[l] = std::max(reach[l], p.reach());
  }
  if (task.carried) {
    const auto& c = *task.carried;
    const Eigen::Vector3d at(c.offset.xyz[0], c.offset.xyz[1], c.offset.xyz[2]);
    auto& r = reach[static_cast<std::size_t>(c.link_index)];
    r = std::max(r, at.norm() + 0.5 * c.size.norm());
  }
  // Children come after parents, so walking the joints backwards finishes each child first.
  const auto& joints = model.joints();
  for (auto j = joints.rbegin(); j != joints.rend(); ++j) {
    double offset = j->origin.translation().norm();
    if (j->type == Joint::Type::kPrismatic)
      offset += std::max(std::abs(j->lower), std::abs(j->upper));
    auto& parent = reach[static_cast<std::size_t>(j->parent)];
    parent = std::max(parent, offset + reach[static_cast<std::size_t>(j->child)]);
  }
  MotionBound bound;
  double sum = 0;
  for (int ji : model.variables()) {
    const Joint& j = joints[static_cast<std::size_t>(ji)];
    const double rho =
        j.type == Joint::Type::kPrismatic ? 1.0 : reach[static_cast<std::size_t>(j.child)];
    bound.lever_arms.push_back(rho);
    sum += rho * rho;
  }
  bound.points_per_step = std::sqrt(sum);
  return bound;
}

}  // namespace fdit::robot
