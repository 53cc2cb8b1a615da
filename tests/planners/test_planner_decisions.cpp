#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "planner_run.h"
#include "support/in_child.h"

namespace fdit {
namespace {

std::string decisions(const char* scene, const char* planner, const Params& params,
                      const char* batches = "5") {
  return runInChild([=] {
    auto p = params;
    p.emplace_back("max_batches", batches);
    return tracedRun(shippedScene(scene), planner, 60.0, p)->observer.text();
  });
}

// FDIT* with its mechanisms switched off (v = 1, no invalid charges) is EIT*: the same
// samples, neighbour sets, tree changes and solutions, decision by decision.
TEST(PlannerDecisions, FditWithTheForceOffIsEit) {
  ompl::RNG::setSeed(21);
  for (const char* scene : {"dw-r4", "rr-r8"}) {
    const std::string eit = decisions(scene, "eit", {});
    const std::string fdit = decisions(scene, "fdit", {{"force", "0"}, {"invalid_charges", "0"}});
    EXPECT_GT(eit.size(), 1000u);
    EXPECT_EQ(eit, fdit) << scene;
  }
}

// The same seed and batch count give the same decisions; the elliptical search changes them.
TEST(PlannerDecisions, AreReproducibleAndTheForceMatters) {
  ompl::RNG::setSeed(22);
  const std::string a = decisions("dw-r4", "fdit", {});
  const std::string b = decisions("dw-r4", "fdit", {});
  const std::string eit = decisions("dw-r4", "eit", {});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, eit);
  EXPECT_EQ(a.find("<child failed>"), std::string::npos);
}

}  // namespace
}  // namespace fdit
