#pragma once

#include "fdit/common/yaml_access.h"
#include "fdit/scene/scene.h"

namespace fdit::scene {

// Reads the `robot:` section of a scene file (README "Robot scenes") into scene.robot and fits
// the rest of the scene to it: `dimension` must equal the robot's moving joints; bounds, when
// the scene gives none, are the URDF joint limits, and given bounds must lie inside them; the
// R^n `obstacles` and `generators` keys make no sense here and are refused. A relative `urdf`
// path starts at the scene file's folder. Every mistake is an InputError at its YAML node (URDF
// errors name the URDF file).
void readRobotSection(const YamlAccess& y, const YAML::Node& root, Scene& scene);

// Writes `robot:` with the URDF embedded as `urdf_text`, so the scene text stands alone.
void writeRobotSection(YAML::Emitter& out, const robot::RobotTask& task);

}  // namespace fdit::scene
