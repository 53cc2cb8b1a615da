#include "fdit/robot/robot_task.h"

namespace fdit::robot {

Eigen::Isometry3d Pose::transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  t.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d carriedPose(const RobotTask& task, const LinkPoses& poses) {
  const CarriedBox& c = *task.carried;
  return poses[static_cast<std::size_t>(c.link_index)] * c.offset.transform();
}

std::string bodyName(const RobotTask& task, BodyId body) {
  switch (body.kind) {
    case BodyId::Kind::kLink:
      return "link '" + task.model.links()[static_cast<std::size_t>(body.index)].name + "'";
    case BodyId::Kind::kCarried:
      return "carried '" + task.carried->label + "'";
    case BodyId::Kind::kWorld:
      return "'" + task.world[static_cast<std::size_t>(body.index)].label + "'";
  }
  return "?";
}

}  // namespace fdit::robot
