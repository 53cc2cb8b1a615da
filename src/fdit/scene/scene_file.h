#pragma once

#include <string>

#include "fdit/scene/scene.h"

namespace fdit::scene {

// The largest dimension a scene may have: the planners' nearest-neighbour index (nn) holds
// points of at most this many coordinates.
constexpr std::size_t kMaxDimension = 64;
// The longest time_limit, in seconds (a deadline beyond it would overflow the clock).
constexpr double kMaxTimeLimit = 1e6;
// The most states one discrete check of the longest motion (the bounds' diagonal) may test:
// resolution >= diagonal / kMaxMotionStates. It also keeps OMPL's motion resolution, the
// fraction resolution / diagonal, well above the smallest OMPL takes (machine epsilon).
constexpr double kMaxMotionStates = 1e6;

struct SceneLoadOptions {
  int instance = 0;  // 0: the scene's default (instance 1 where it has instances)
};

// Reads, expands and checks a scene file (format: README "Scene files"). Any problem, from an
// unreadable file to a start in collision, throws InputError naming file, line and column.
Scene loadSceneFile(const std::string& path, const SceneLoadOptions& options = {});

// The same from text; `file_label` names the text in messages.
Scene loadSceneText(const std::string& text, const std::string& file_label,
                    const SceneLoadOptions& options = {});

// The expanded scene as a scene file: generators replaced by their boxes, every number written
// so it reads back exactly. loadSceneText(sceneToYaml(s)) rebuilds s (a trace embeds this).
std::string sceneToYaml(const Scene& scene);

}  // namespace fdit::scene
