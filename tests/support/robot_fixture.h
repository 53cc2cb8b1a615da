#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fdit/robot/robot_checker.h"
#include "fdit/robot/robot_task.h"
#include "fdit/scene/scene_file.h"

namespace fdit::robot::testing {

// The shelf scene, loaded once per suite (tests run from the repository root).
inline const scene::Scene& shelfScene() {
  static const scene::Scene scene = scene::loadSceneFile("scenes/darko-shelf.yaml");
  return scene;
}

inline BodyId worldBody(const robot::RobotTask& task, const std::string& label) {
  for (std::size_t i = 0; i < task.world.size(); ++i) {
    if (task.world[i].label == label) return {BodyId::Kind::kWorld, static_cast<int>(i)};
  }
  ADD_FAILURE() << "no world box '" << label << "'";
  return {BodyId::Kind::kWorld, -1};
}

inline BodyId linkBody(const robot::RobotTask& task, const std::string& name) {
  const int l = task.model.findLink(name);
  EXPECT_GE(l, 0) << "no link '" << name << "'";
  return {BodyId::Kind::kLink, l};
}

inline bool hasContact(const std::vector<Contact>& contacts, BodyId a, BodyId b) {
  for (const Contact& c : contacts) {
    if ((c.a == a && c.b == b) || (c.a == b && c.b == a)) return true;
  }
  return false;
}

}  // namespace fdit::robot::testing
