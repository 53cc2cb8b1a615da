#include "validity/make_checker.h"

#include <stdexcept>

#include "validity/box_world.h"

namespace fdit {

std::unique_ptr<StateChecker> makeStateChecker(const Scene& scene) {
  if (scene.robot) throw std::logic_error("robot scenes are not supported by this build");
  return std::make_unique<BoxWorld>(scene);
}

}  // namespace fdit
