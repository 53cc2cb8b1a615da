#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdit/robot/forward_kinematics.h"
#include "fdit/robot/robot_model.h"

namespace fdit::robot {

// A placement as a scene file writes it: translation, then URDF roll-pitch-yaw (R = Rz Ry Rx).
// The numbers are kept so a scene written back says exactly what was read.
struct Pose {
  std::array<double, 3> xyz{0, 0, 0};
  std::array<double, 3> rpy{0, 0, 0};
  Eigen::Isometry3d transform() const;
};

using Rgb = std::array<double, 3>;

// A solid box of the world (shelf board, container, pallet), centred at its pose.
struct WorldBox {
  std::string label;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // edge lengths
  Pose pose;
  std::optional<Rgb> color;  // for drawing only; the renderer picks one when absent
};

// The box the gripper holds, fixed to a link: it moves with that link and collides with the
// world and with every link not rigidly joined or adjacent to it.
struct CarriedBox {
  std::string label = "carried";
  std::string link;     // name of the link it is fixed to
  int link_index = -1;  // that link in RobotModel::links()
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose offset;  // the box centre in the link's frame
  std::optional<Rgb> color;
};

// What a robot scene adds to Scene (which forward-declares it here): the robot, with the URDF
// text it came from so a scene written back needs no other file, the world of boxes and the
// carried box.
struct RobotTask {
  std::string urdf_text;
  robot::RobotModel model;
  std::vector<robot::WorldBox> world;
  std::optional<robot::CarriedBox> carried;
};

// Where the carried box is, given the link poses of a configuration (task.carried must be set).
Eigen::Isometry3d carriedPose(const RobotTask& task, const LinkPoses& poses);

// A solid of a robot scene, for collision reports and drawing: a link, the carried box or a
// world box (index into model links or task.world; unused for the carried box).
struct BodyId {
  enum class Kind : std::uint8_t { kLink, kCarried, kWorld };
  Kind kind = Kind::kLink;
  int index = 0;
  bool operator==(const BodyId& o) const { return kind == o.kind && index == o.index; }
};

struct Contact {
  BodyId a, b;
};

std::string bodyName(const RobotTask& task, BodyId body);

}  // namespace fdit::robot
