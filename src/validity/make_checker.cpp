#include "validity/make_checker.h"

#include <stdexcept>

#include "robot/robot_checker.h"
#include "validity/box_motion.h"
#include "validity/box_world.h"
#include "validity/discrete_motion.h"

namespace fdit {

std::unique_ptr<StateChecker> makeStateChecker(const Scene& scene) {
  if (scene.robot) return std::make_unique<robot::RobotChecker>(scene);
  return std::make_unique<BoxWorld>(scene);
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
