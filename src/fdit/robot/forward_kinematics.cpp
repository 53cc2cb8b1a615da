#include "fdit/robot/forward_kinematics.h"

namespace fdit::robot {

void forwardKinematics(const RobotModel& model, const double* q, LinkPoses& poses) {
  poses.resize(model.links().size());
  poses[0] = Eigen::Isometry3d::Identity();
  // Joints are stored parents first, so each parent pose is final when its child is reached.
  for (const Joint& j : model.joints()) {
    Eigen::Isometry3d t = poses[static_cast<std::size_t>(j.parent)] * j.origin;
    if (j.type == Joint::Type::kRevolute) {
      t.rotate(Eigen::AngleAxisd(q[j.variable], j.axis));
    } else if (j.type == Joint::Type::kPrismatic) {
      t.translate(q[j.variable] * j.axis);
    }
    poses[static_cast<std::size_t>(j.child)] = t;
  }
}

LinkPoses forwardKinematics(const RobotModel& model, const double* q) {
  LinkPoses poses;
  forwardKinematics(model, q, poses);
  return poses;
}

}  // namespace fdit::robot
