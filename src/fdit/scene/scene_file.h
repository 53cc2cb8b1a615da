#pragma once

#include <string>

#include "fdit/scene/scene.h"

namespace fdit::scene {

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
