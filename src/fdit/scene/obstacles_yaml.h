#pragma once

#include <string>
#include <vector>

#include "fdit/validity/box.h"

namespace fdit::scene {

// The `obstacles:` entry of an expanded scene (sceneToYaml) as yaml-cpp's emitter writes it,
// byte for byte: a block sequence of flow maps, doubles at 17 significant digits. A random
// scene has thousands of doubles, and the emitter spends ~10,000 instructions on each (a
// string stream per value), which was most of a traced run's fixed cost; this writes them with
// std::to_chars. Returns false, writing nothing, when a label is one the emitter might quote
// or escape: the caller then emits the entry with yaml-cpp.
bool appendPlainObstaclesYaml(const std::vector<validity::Box>& obstacles, std::string& out);

// The same entry written by yaml-cpp's emitter (no final newline): for any labels.
std::string emittedObstaclesYaml(const std::vector<validity::Box>& obstacles);

}  // namespace fdit::scene
