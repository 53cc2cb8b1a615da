#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fdit/common/input_error.h"
#include "fdit/common/rng.h"
#include "fdit/robot/robot_checker.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/scene/scene_file.h"
#include "support/robot_fixture.h"

namespace fdit {
namespace {

using robot::testing::shelfScene;

// A small robot scene; relative paths start at the label's folder, so "scenes/x.yaml" reads
// scenes/darko/darko.urdf.
std::string robotSceneText() {
  return "dimension: 8\n"
         "start: [0, 0, 0, 0, -1.5, 0, 1.5, 0]\n"
         "goal:\n"
         "  state: [0.1, 0.2, 0, 0, -1.5, 0, 1.5, 0]\n"
         "resolution: 0.0018\n"
         "robot:\n"
         "  urdf: darko/darko.urdf\n"
         "  carried: {link: panda_tcp, size: [0.2, 0.1, 0.1], xyz: [0, 0, 0.06]}\n"
         "  world:\n"
         "    - {label: floor, size: [4, 4, 0.05], xyz: [0, 0, -0.025]}\n";
}

InputError loadError(const std::string& text, const std::string& label = "scenes/x.yaml") {
  try {
    scene::loadSceneText(text, label);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(RobotSceneFile, BoundsDefaultToTheJointLimits) {
  const scene::Scene s = scene::loadSceneText(robotSceneText(), "scenes/x.yaml");
  ASSERT_TRUE(s.robot);
  EXPECT_EQ(s.motion_check, scene::MotionCheck::kDiscrete);
  EXPECT_DOUBLE_EQ(s.lower[0], -0.6);
  EXPECT_DOUBLE_EQ(s.upper[0], 0.6);
  EXPECT_DOUBLE_EQ(s.lower[4], -3.0718);
  EXPECT_DOUBLE_EQ(s.upper[6], 3.7525);
  EXPECT_EQ(s.robot->world.size(), 1u);
  EXPECT_EQ(s.robot->carried->link, "panda_tcp");
}

TEST(RobotSceneFile, WrittenBackItNeedsNoOtherFile) {
  const scene::Scene& s = shelfScene();
  const std::string yaml = scene::sceneToYaml(s);
  EXPECT_EQ(yaml.find("urdf: "), std::string::npos);
  EXPECT_NE(yaml.find("urdf_text"), std::string::npos);
  // A label in a folder without the URDF: only the embedded text can make this load.
  const scene::Scene back = scene::loadSceneText(yaml, "/nonexistent/elsewhere.yaml");
  ASSERT_TRUE(back.robot);
  EXPECT_EQ(back.robot->urdf_text, s.robot->urdf_text);
  EXPECT_EQ(back.robot->model.links().size(), s.robot->model.links().size());
  ASSERT_EQ(back.robot->world.size(), s.robot->world.size());
  for (std::size_t i = 0; i < s.robot->world.size(); ++i) {
    EXPECT_EQ(back.robot->world[i].label, s.robot->world[i].label);
    EXPECT_EQ(back.robot->world[i].size, s.robot->world[i].size);
    EXPECT_EQ(back.robot->world[i].pose.xyz, s.robot->world[i].pose.xyz);
    EXPECT_EQ(back.robot->world[i].color, s.robot->world[i].color);
  }
  EXPECT_EQ(back.robot->carried->size, s.robot->carried->size);
  EXPECT_EQ(back.start, s.start);
  EXPECT_EQ(back.goal, s.goal);
  EXPECT_EQ(back.lower, s.lower);
  EXPECT_EQ(back.resolution, s.resolution);
  // Same answers everywhere.
  const auto a = scene::makeRobotChecker(s);
  const auto b = scene::makeRobotChecker(back);
  StableRng rng(5);
  std::vector<double> q(8);
  for (int i = 0; i < 500; ++i) {
    for (std::size_t k = 0; k < 8; ++k) q[k] = rng.uniform(s.lower[k], s.upper[k]);
    ASSERT_EQ(a.isValid(q.data()), b.isValid(q.data()));
  }
}

TEST(RobotSceneFile, MissingUrdfFileNamesTheKey) {
  const auto e = loadError(replaced(robotSceneText(), "darko/darko.urdf", "darko/none.urdf"));
  EXPECT_EQ(e.where().file, "scenes/x.yaml");
  EXPECT_EQ(e.where().line, 7);
  EXPECT_NE(e.message().find("cannot read the URDF file 'scenes/darko/none.urdf'"),
            std::string::npos)
      << e.what();
}

TEST(RobotSceneFile, UnknownCarriedLinkListsTheLinks) {
  const auto e = loadError(replaced(robotSceneText(), "link: panda_tcp", "link: gripper"));
  EXPECT_EQ(e.where().line, 8);
  EXPECT_NE(e.message().find("unknown link 'gripper'"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("panda_tcp"), std::string::npos) << e.what();
}

TEST(RobotSceneFile, WrongJointCountNamesTheJoints) {
  std::string text = replaced(robotSceneText(), "dimension: 8", "dimension: 7");
  const auto e = loadError(text);
  EXPECT_EQ(e.where().line, 1);
  EXPECT_NE(e.message().find("has 8 moving joints"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("base_x"), std::string::npos) << e.what();
}

TEST(RobotSceneFile, StartInCollisionNamesTheBodies) {
  // Wrist folded flat: the forearm meets the flange housing.
  const auto e = loadError(replaced(robotSceneText(), "start: [0, 0, 0, 0, -1.5, 0, 1.5, 0]",
                                    "start: [0, 0, 0, 0, -1.5, 0, 0.02, 0]"));
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("is in collision"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("link 'panda_link5' touches link 'panda_link7'"), std::string::npos)
      << e.what();
}

TEST(RobotSceneFile, OtherMistakesAreInputErrorsAtTheirNode) {
  struct Case {
    std::string from, to, expect;
    int line;
  };
  const Case cases[] = {
      {"dimension: 8\n", "dimension: 8\nbounds: [-4, 4]\n", "reach outside the limits", 2},
      {"dimension: 8\n", "dimension: 8\nobstacles: []\n", "put its boxes in robot.world", 2},
      {"resolution: 0.0018\n", "resolution: 0.0018\nmotion_check: exact\n",
       "needs motion_check: discrete", 6},
      {"size: [4, 4, 0.05]", "size: [4, 0, 0.05]", "edge lengths above 0", 10},
      {"xyz: [0, 0, -0.025]", "xyz: [0, 0]", "a list of 3 numbers", 10},
      {"  urdf: darko/darko.urdf\n", "  urdf_text: \"<robot name='r'>\"\n", "in robot.urdf_text",
       7},
      {"  urdf: darko/darko.urdf\n", "", "missing 'urdf'", 7},
      {"  carried:", "  held:", "unknown key 'held'", 8},
  };
  for (const Case& c : cases) {
    const auto e = loadError(replaced(robotSceneText(), c.from, c.to));
    EXPECT_EQ(e.where().line, c.line) << c.to << ": " << e.what();
    EXPECT_NE(e.message().find(c.expect), std::string::npos) << c.to << ": " << e.what();
  }
}

}  // namespace
}  // namespace fdit
