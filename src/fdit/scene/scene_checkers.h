#pragma once

#include <memory>

#include "fdit/robot/robot_checker.h"
#include "fdit/scene/scene.h"
#include "fdit/validity/motion_checker.h"
#include "fdit/validity/state_checker.h"

namespace fdit::scene {

// The checker a scene needs: its box world, or for a robot scene the robot's collision model.
std::unique_ptr<validity::StateChecker> makeStateChecker(const Scene& scene);

// A robot scene's checker (scene.robot must be set), for the callers that need its kinematics
// and contacts as well as validity.
robot::RobotChecker makeRobotChecker(const Scene& scene);

// The motion checker the scene asks for (`motion_check`), over `states` (which it must outlive
// and must be the checker makeStateChecker made for this scene).
std::unique_ptr<validity::MotionChecker> makeMotionChecker(const Scene& scene,
                                                           const validity::StateChecker& states);

}  // namespace fdit::scene
