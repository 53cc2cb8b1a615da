#include <gtest/gtest.h>
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "fdit/planners/registry.h"
#include "fdit/run/plan_run.h"
#include "fdit/scene/scene_file.h"
#include "support/path_check.h"
#include "support/planner_case.h"

namespace fdit {
namespace {

class BaselineSolves : public ::testing::TestWithParam<PlannerCase> {};

// Each baseline solves the scene on fixed seeds, and the path it returns is collision-free at
// ten times the scene's resolution. The bound is generous and the run ends at its first
// solution: whether it solves, not how fast on a loaded machine, is what this tests (the
// benchmarks measure speed).
TEST_P(BaselineSolves, WithAValidPath) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(42);
  const auto scene = std::make_shared<const scene::Scene>(
      scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/" + GetParam().scene + ".yaml"));
  int solved = 0;
  constexpr int kRuns = 3;
  for (int run = 0; run < kRuns; ++run) {
    run::OmplProblem problem = run::makeOmplProblem(scene);
    auto planner = planners::makePlanner(GetParam().planner, problem.si);
    const run::RunResult r = run::runPlanner(problem, *planner, {20 * scene->time_limit, true});
    if (!r.solved) continue;
    ++solved;
    EXPECT_TRUE(pathIsValid(*scene, *problem.checker, r.path));
    EXPECT_NEAR(pathLength(r.path), *r.c_final, 1e-9);
    EXPECT_LE(*r.c_final, *r.c_init + 1e-12);
    EXPECT_LE(*r.t_init, r.wall_time);
    EXPECT_GT(r.state_checks, 0u);
  }
  EXPECT_EQ(solved, kRuns);
}

INSTANTIATE_TEST_SUITE_P(
    Planners, BaselineSolves,
    ::testing::Values(PlannerCase{"rrtconnect", "corridor-2d"}, PlannerCase{"rrtconnect", "dw-r4"},
                      PlannerCase{"informed-rrtstar", "corridor-2d"},
                      PlannerCase{"informed-rrtstar", "dw-r4"},
                      PlannerCase{"bitstar", "corridor-2d"}, PlannerCase{"bitstar", "dw-r4"},
                      PlannerCase{"abitstar", "corridor-2d"}, PlannerCase{"abitstar", "dw-r4"},
                      PlannerCase{"aitstar", "corridor-2d"}, PlannerCase{"aitstar", "dw-r4"}),
    plannerCaseName<::testing::TestParamInfo<PlannerCase>>);

TEST(PlannerRegistry, UnknownNamesListTheKnownOnes) {
  const auto scene = std::make_shared<const scene::Scene>(
      scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/dw-r4.yaml"));
  run::OmplProblem problem = run::makeOmplProblem(scene);
  try {
    planners::makePlanner("rrt-sharp", problem.si);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("aitstar"), std::string::npos) << e.what();
  }
  auto planner = planners::makePlanner("bitstar", problem.si);
  try {
    planners::setPlannerParameter(*planner, "samples", "100");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("samples_per_batch"), std::string::npos) << e.what();
  }
  planners::setPlannerParameter(*planner, "samples_per_batch", "123");
  bool found = false;
  for (const auto& [name, value] : planners::plannerParameters(*planner)) {
    if (name == "samples_per_batch") found = value == "123";
  }
  EXPECT_TRUE(found);
}

TEST(PlannerRegistry, PaperSettingsAreTheDefaults) {
  const auto scene = std::make_shared<const scene::Scene>(
      scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/dw-r4.yaml"));
  run::OmplProblem problem = run::makeOmplProblem(scene);
  for (const char* name : {"bitstar", "abitstar", "aitstar"}) {
    auto planner = planners::makePlanner(name, problem.si);
    std::map<std::string, std::string> p;
    planner->params().getParams(p);
    EXPECT_EQ(p["samples_per_batch"], "200") << name;
    EXPECT_EQ(std::stod(p["rewire_factor"]), 1.001) << name;
    EXPECT_EQ(p["use_k_nearest"], "1") << name;
    EXPECT_EQ(p["use_graph_pruning"], "1") << name;
  }
  auto rrt = planners::makePlanner("informed-rrtstar", problem.si);
  std::map<std::string, std::string> p;
  rrt->params().getParams(p);
  EXPECT_EQ(std::stod(p["goal_bias"]), 0.05);
}

}  // namespace
}  // namespace fdit
