#pragma once

#include <memory>
#include <vector>

#include "fdit/robot/forward_kinematics.h"
#include "fdit/robot/robot_collision.h"
#include "fdit/robot/robot_task.h"
#include "fdit/validity/state_checker.h"

namespace fdit::robot {

// The validity seam for robot scenes: a configuration is valid when it lies within the scene's
// joint bounds and no checked pair of bodies touches (RobotCollision). Also what the 3D view
// asks for link poses and for the bodies to draw red, so kinematics lives in one place.
// Not thread-safe (one checker per thread).
class RobotChecker final : public validity::StateChecker {
 public:
  RobotChecker(std::shared_ptr<const RobotTask> task, std::vector<double> lower,
               std::vector<double> upper);

  std::size_t dimension() const override { return lower_.size(); }
  bool isValid(const double* q) const override;

  const RobotTask& task() const { return *task_; }
  bool withinBounds(const double* q) const;
  LinkPoses linkPoses(const double* q) const;
  // Colliding pairs at q, each once (bounds are not considered).
  std::vector<Contact> contacts(const double* q) const;
  // Smallest distance between two bodies at q; 0 when they touch.
  double distance(const double* q, BodyId a, BodyId b) const;

 private:
  std::shared_ptr<const RobotTask> task_;
  std::vector<double> lower_, upper_;
  RobotCollision collision_;
  mutable LinkPoses poses_;  // scratch for isValid
};

// " (link 'a' touches 'b', ...)" naming the contacts at q, for messages such as "start ... is in
// collision"; "" when there are none or `checker` is not a RobotChecker.
std::string describeContacts(const validity::StateChecker& checker, const double* q);

}  // namespace fdit::robot
