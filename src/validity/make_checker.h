#pragma once

#include <memory>

#include "scene/scene.h"
#include "validity/state_checker.h"

namespace fdit {

// The checker a scene needs: its box world, or for a robot scene the robot's collision model.
std::unique_ptr<StateChecker> makeStateChecker(const Scene& scene);

}  // namespace fdit
