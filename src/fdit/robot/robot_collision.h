#pragma once

#include <memory>
#include <vector>

#include "fdit/robot/forward_kinematics.h"
#include "fdit/robot/robot_task.h"

namespace fdit::robot {

// FCL collision checking of a robot scene at given link poses. Checked pairs: every link and
// the carried box against every world box, and robot bodies against each other unless they are
// rigidly joined (fixed joints) or joined by a single moving joint ("adjacent"). The carried box
// belongs to the link it is fixed to, so the gripper holding it is never a contact.
// Not thread-safe: queries move the FCL objects it owns.
class RobotCollision {
 public:
  // Keeps a reference to `task`, which must outlive this object.
  explicit RobotCollision(const RobotTask& task);
  ~RobotCollision();
  RobotCollision(const RobotCollision&) = delete;
  RobotCollision& operator=(const RobotCollision&) = delete;

  // True as soon as one checked pair touches or overlaps.
  bool inCollision(const LinkPoses& poses) const;
  // Every checked pair of bodies that touches or overlaps, each pair once.
  std::vector<Contact> contacts(const LinkPoses& poses) const;
  // Smallest distance between any primitives of two bodies; 0 when they touch or overlap.
  double distance(const LinkPoses& poses, BodyId a, BodyId b) const;
  // Whether the pair is checked at all.
  bool checksPair(BodyId a, BodyId b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdit::robot
