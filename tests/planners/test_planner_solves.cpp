#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <set>

#include "fdit/scene/scene_checkers.h"
#include "planner_run.h"
#include "support/path_check.h"
#include "support/planner_case.h"

namespace fdit {
namespace {

class PlannerSolves : public ::testing::TestWithParam<PlannerCase> {};

// On fixed seeds each planner solves the scene within a few batches (a bound in decisions,
// not in seconds, so the test means the same on a loaded machine); the path is valid when
// checked at a tenth of the scene's resolution, its length is the reported cost, and the
// solution cost never increases during the run.
TEST_P(PlannerSolves, WithAValidPathAndACostThatNeverIncreases) {
  ompl::RNG::setSeed(11);
  const auto scene = shippedScene(GetParam().scene);
  const auto checker = scene::makeStateChecker(*scene);
  for (int run = 0; run < 3; ++run) {
    const auto traced = tracedRun(scene, GetParam().planner, 30.0, {{"max_batches", "6"}});
    const run::RunResult& r = traced->result;
    ASSERT_TRUE(r.solved) << "run " << run;
    EXPECT_TRUE(pathIsValid(*scene, *checker, r.path)) << "run " << run;
    EXPECT_NEAR(pathLength(r.path), *r.c_final, 1e-9);
    const auto& costs = traced->observer.solution_costs;
    ASSERT_FALSE(costs.empty());
    EXPECT_DOUBLE_EQ(costs.front(), *r.c_init);
    EXPECT_DOUBLE_EQ(costs.back(), *r.c_final);
    for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LT(costs[i], costs[i - 1]);
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, PlannerSolves,
                         ::testing::Values(PlannerCase{"eit", "corridor-2d"},
                                           PlannerCase{"eit", "dw-r4"}, PlannerCase{"eit", "rr-r4"},
                                           PlannerCase{"fdit", "corridor-2d"},
                                           PlannerCase{"fdit", "dw-r4"},
                                           PlannerCase{"fdit", "rr-r4"}),
                         plannerCaseName<::testing::TestParamInfo<PlannerCase>>);

// The other kinds of problem (issue 11): a wall with one small window and the goal in a box
// with one opening, in R^2 and R^4. EIT* solves each with a valid path within 20 batches (the
// enclosure in R^4 can take more than 6).
class OtherProblemsSolve : public ::testing::TestWithParam<const char*> {};

TEST_P(OtherProblemsSolve, ByEitWithAValidPath) {
  ompl::RNG::setSeed(11);
  const auto scene = shippedScene(GetParam());
  const auto checker = scene::makeStateChecker(*scene);
  for (int run = 0; run < 3; ++run) {
    const auto traced = tracedRun(scene, "eit", 30.0, {{"max_batches", "20"}});
    const run::RunResult& r = traced->result;
    ASSERT_TRUE(r.solved) << "run " << run;
    EXPECT_TRUE(pathIsValid(*scene, *checker, r.path)) << "run " << run;
    EXPECT_NEAR(pathLength(r.path), *r.c_final, 1e-9);
  }
}

std::string otherSceneName(const ::testing::TestParamInfo<const char*>& param) {
  std::string name = param.param;
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, OtherProblemsSolve,
                         ::testing::Values("narrow-r2", "narrow-r4", "enclosure-r2",
                                           "enclosure-r4"),
                         otherSceneName);

// The authors' code as `variant=reference` solves the small problems with valid paths too.
class ReferenceSolves : public ::testing::TestWithParam<const char*> {};

TEST_P(ReferenceSolves, WithAValidPathAndACostThatNeverIncreases) {
  ompl::RNG::setSeed(12);
  const auto scene = shippedScene(GetParam());
  const auto checker = scene::makeStateChecker(*scene);
  for (int run = 0; run < 3; ++run) {
    const auto traced = tracedRun(scene, "fdit", scene->time_limit, {{"variant", "reference"}});
    const run::RunResult& r = traced->result;
    ASSERT_TRUE(r.solved) << "run " << run;
    EXPECT_TRUE(pathIsValid(*scene, *checker, r.path)) << "run " << run;
    EXPECT_NEAR(pathLength(r.path), *r.c_final, 1e-9);
    const auto& costs = traced->observer.solution_costs;
    ASSERT_FALSE(costs.empty());
    EXPECT_DOUBLE_EQ(costs.front(), *r.c_init);
    for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LT(costs[i], costs[i - 1]);
  }
}

std::string sceneName(const ::testing::TestParamInfo<const char*>& param) {
  std::string name = param.param;
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReferenceSolves,
                         ::testing::Values("corridor-2d", "dw-r4", "rr-r4"), sceneName);

// In the reference the force code runs only where the forward search expands a vertex first
// in a batch (mostly the start): every other query is the reverse search's plain r-disc
// query, which fills the one list both searches share. The batches report OMPL's integer k.
TEST(Planner, TheReferenceRunsTheForceOnlyForForwardExpansions) {
  ompl::RNG::setSeed(10);
  const auto traced = tracedRun(shippedScene("dw-r8"), "fdit", 30.0,
                                {{"variant", "reference"}, {"max_batches", "3"}});
  std::size_t elliptical = 0, start = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& q : traced->observer.queries) {
    EXPECT_TRUE(seen.insert({q.vertex, q.batch}).second) << q.vertex << " in batch " << q.batch;
    if (!q.elliptical) {
      EXPECT_EQ(q.k, 0u);  // r-disc
      EXPECT_EQ(q.steps.size(), 1u);
      continue;
    }
    ++elliptical;
    start += q.vertex == 0 ? 1 : 0;
    EXPECT_GT(q.k, 0u);
    EXPECT_LE(q.steps.size(), 5u);  // the ball, three refinements, the widened or plain query
  }
  EXPECT_EQ(start, 4u);  // the start, in batch 0 and in each of the three batches
  EXPECT_LT(elliptical, traced->observer.queries.size() / 10);
  // k = ceil(1.001 * floor(e + e/8) * ln q) = ceil(3.003 ln q).
  for (const auto& l : traced->observer.lines) {
    if (l.rfind("batch 1 ", 0) == 0) {
      EXPECT_EQ(l.rfind("batch 1 k 16 ", 0), 0u) << l;
    }
  }
}

// In the reference's batch 0 the start has no neighbours (the charge pool is still empty), so
// the forward queue is empty while the reverse search holds the goal's edge to the start. Their
// EIT* stops the reverse search then and samples; ours (OMPL >= 2.0) goes on and checks that
// edge first (on dw-r4 it crosses the wall).
TEST(Planner, TheReverseSearchStopsWithAnEmptyForwardQueueOnlyWhenAsked) {
  auto batch0 = [](const char* flag) {
    ompl::RNG::setSeed(15);
    const auto traced = tracedRun(
        shippedScene("dw-r4"), "fdit", 30.0,
        {{"variant", "reference"}, {"reverse_when_forward_empty", flag}, {"max_batches", "1"}});
    std::vector<std::string> before_batch1;
    for (const auto& l : traced->observer.lines) {
      if (l.rfind("batch 1 ", 0) == 0) break;
      if (l.rfind("tree ", 0) == 0) before_batch1.push_back(l);
    }
    return before_batch1;
  };
  EXPECT_TRUE(batch0("0").empty());
  EXPECT_EQ(batch0("1"), (std::vector<std::string>{"tree invalid_edge 1 0"}));
}

// With the reverse search's own plain list (per_search) a vertex can be asked twice a batch;
// with the shared list never.
TEST(Planner, APerSearchCacheAsksSomeVerticesTwiceASharedOneNever) {
  ompl::RNG::setSeed(14);
  auto twice = [](const Params& params) {
    Params p = params;
    p.emplace_back("max_batches", "3");
    const auto traced = tracedRun(shippedScene("rr-r4"), "fdit", 30.0, p);
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    std::size_t repeated = 0;
    for (const auto& q : traced->observer.queries)
      repeated += seen.insert({q.vertex, q.batch}).second ? 0 : 1;
    return repeated;
  };
  EXPECT_GT(twice({{"reverse_elliptical", "0"}}), 0u);
  EXPECT_EQ(twice({{"reverse_elliptical", "0"}, {"neighbour_cache", "shared"}}), 0u);
}

TEST(Planner, CostImprovesAsBatchesArrive) {
  ompl::RNG::setSeed(3);
  for (const char* planner : {"eit", "fdit"}) {
    const auto traced = tracedRun(shippedScene("dw-r4"), planner, 30.0, {{"max_batches", "20"}});
    ASSERT_TRUE(traced->result.solved) << planner;
    EXPECT_LT(*traced->result.c_final, *traced->result.c_init) << planner;
    EXPECT_GE(traced->observer.solution_costs.size(), 2u) << planner;
  }
}

TEST(Planner, BatchLimitEndsTheRunAfterThatManyBatches) {
  ompl::RNG::setSeed(5);
  const auto traced = tracedRun(shippedScene("dw-r4"), "fdit", 30.0, {{"max_batches", "3"}});
  const auto& lines = traced->observer.lines;
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "end batch limit");
  int batches = 0;
  for (const auto& l : lines) batches += l.rfind("batch ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(batches, 4);  // batch 0 (start and goal) and three sampled ones
}

TEST(Planner, QueriesEachVertexOncePerBatch) {
  ompl::RNG::setSeed(9);
  for (const char* planner : {"eit", "fdit"}) {
    const auto traced = tracedRun(shippedScene("rr-r4"), planner, 30.0, {{"max_batches", "4"}});
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (const auto& q : traced->observer.queries) {
      EXPECT_TRUE(seen.insert({q.vertex, q.batch}).second)
          << planner << ": vertex " << q.vertex << " queried twice in batch " << q.batch;
    }
    EXPECT_GT(seen.size(), 100u);
  }
}

TEST(Planner, FditKeepsInvalidSamplesAsChargesAndRefines) {
  ompl::RNG::setSeed(13);
  const auto traced = tracedRun(shippedScene("corridor-2d"), "fdit", 30.0, {{"max_batches", "3"}});
  std::size_t invalid = 0, refined = 0, lowered = 0;
  for (const auto& l : traced->observer.lines) {
    if (l.rfind("batch ", 0) == 0)
      invalid += static_cast<std::size_t>(std::count(l.begin(), l.end(), 'i'));
  }
  for (const auto& q : traced->observer.queries) {
    ASSERT_TRUE(q.elliptical);
    ASSERT_FALSE(q.steps.empty());
    EXPECT_NEAR(q.steps[0].phi, q.steps[0].negatives / double(q.k), 1e-12);
    if (q.steps.size() > 1) {
      ++refined;
      EXPECT_GE(q.steps[q.steps.size() - 2].phi, 0.1);  // it only refines while Phi >= phi_max
      if (q.steps.back().phi < q.steps.front().phi) ++lowered;
    } else {
      EXPECT_LT(q.steps[0].phi, 0.1);
    }
    EXPECT_LE(q.steps.size(), 9u);  // the ball and at most max_steps = 8 refinements
  }
  EXPECT_GT(invalid, 100u);
  EXPECT_GT(refined, 10u);
  EXPECT_GT(lowered, refined / 4);
}

}  // namespace
}  // namespace fdit
