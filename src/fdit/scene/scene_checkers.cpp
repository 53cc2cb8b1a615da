#include "fdit/scene/scene_checkers.h"

#include <stdexcept>

#include "fdit/robot/robot_checker.h"
#include "fdit/validity/box_motion.h"
#include "fdit/validity/box_world.h"
#include "fdit/validity/discrete_motion.h"

namespace fdit {

std::unique_ptr<StateChecker> makeStateChecker(const Scene& scene) {
  if (scene.robot) {
    return std::make_unique<robot::RobotChecker>(scene.robot, scene.lower, scene.upper);
  }
  return std::make_unique<BoxWorld>(scene.lower, scene.upper, scene.obstacles);
}

robot::RobotChecker makeRobotChecker(const Scene& scene) {
  if (!scene.robot) throw std::invalid_argument("makeRobotChecker needs a robot scene");
  return robot::RobotChecker(scene.robot, scene.lower, scene.upper);
}

std::unique_ptr<MotionChecker> makeMotionChecker(const Scene& scene, const StateChecker& states) {
  if (scene.motion_check == MotionCheck::kExact) {
    const auto* world = dynamic_cast<const BoxWorld*>(&states);
    if (!world) throw std::logic_error("exact motion checks need a box world");
    return std::make_unique<BoxMotionChecker>(*world, scene.resolution);
  }
  return std::make_unique<DiscreteMotionChecker>(states, scene.resolution);
}

}  // namespace fdit
