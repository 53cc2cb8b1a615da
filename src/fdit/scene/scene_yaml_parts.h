#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fdit/scene/scene_file.h"
#include "fdit/validity/box.h"

namespace YAML {
class Emitter;
}

// The parts of an expanded scene (sceneToYaml), each a top-level map's entries: the head
// (name to time_limit), the obstacles, the robot (robot_section.h). Written one after the
// other they are the bytes one emitter writes for the whole map (tests/scene/test_scene_yaml.cpp).
namespace fdit::scene {

// One top-level block map's text (no final newline), its entries written by `write_entries`.
std::string emittedMap(const std::function<void(YAML::Emitter&)>& write_entries);

// Writes the head's entries into a map `out` has begun.
void writeSceneHead(YAML::Emitter& out, const Scene& s);
// Writes the `obstacles` entry into a map `out` has begun.
void writeObstaclesEntry(YAML::Emitter& out, const std::vector<validity::Box>& obstacles);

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
