#include "fdit/scene/scene_checkers.h"

#include <stdexcept>

#include "fdit/robot/robot_checker.h"
#include "fdit/validity/box_motion.h"
#include "fdit/validity/box_world.h"
#include "fdit/validity/discrete_motion.h"

namespace fdit::scene {

std::unique_ptr<validity::StateChecker> makeStateChecker(const Scene& scene) {
  if (scene.robot) {
    return std::make_unique<robot::RobotChecker>(scene.robot, scene.lower, scene.upper);
  }
  return std::make_unique<validity::BoxWorld>(scene.lower, scene.upper, scene.obstacles);
}

robot::RobotChecker makeRobotChecker(const Scene& scene) {
  if (!scene.robot) throw std::invalid_argument("makeRobotChecker needs a robot scene");
  return robot::RobotChecker(scene.robot, scene.lower, scene.upper);
}

std::unique_ptr<validity::MotionChecker> makeMotionChecker(const Scene& scene,
                                                           const validity::StateChecker& states) {
  if (scene.motion_check == MotionCheck::kExact) {
    const auto* world = dynamic_cast<const validity::BoxWorld*>(&states);
    if (!world) throw std::logic_error("exact motion checks need a box world");
    return std::make_unique<validity::BoxMotionChecker>(*world, scene.resolution);
  }
  return std::make_unique<validity::DiscreteMotionChecker>(states, scene.resolution);
}

}  // namespace fdit::scene
