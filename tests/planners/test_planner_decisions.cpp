#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <sstream>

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

// The reference variant with the switches that change its neighbours turned back (k-nearest,
// both searches elliptical, the paper's k constant, k others, the reverse search going on
// alone) has a final set that is a subset of the plain k-NN minus start and goal, not the
// plain k-NN itself. Without the charge pool of every drawn sample and the k-valid count the
// widened query still holds every sample in R^8 (k^3 >= the pool), and turning the force off
// leaves the plain k-NN: then every decision is EIT*'s.
TEST(PlannerDecisions, TheReferenceWithItsNeighbourSwitchesTurnedBackIsEit) {
  ompl::RNG::setSeed(23);
  const Params back = {
      {"variant", "reference"}, {"use_k_nearest", "1"},      {"k_constant", "paper"},
      {"k_includes_self", "0"}, {"reverse_elliptical", "1"}, {"reverse_when_forward_empty", "1"},
      {"charge_pool", "graph"}, {"metric", "euclidean"},     {"ellipse", "axis"},
      {"force", "0"},           {"invalid_charges", "0"}};
  const std::string eit = decisions("rr-r8", "eit", {}, "3");
  EXPECT_EQ(decisions("rr-r8", "fdit", back, "3"), eit);
  // The reference itself decides differently: r-disc neighbours, from the first batch on.
  EXPECT_NE(decisions("rr-r8", "fdit", {{"variant", "reference"}}, "3"), eit);
}

// EIT* uses no force: its records carry none (and the run computes none) unless trace_forces
// asks, and asking changes no decision. FDIT* records the force of every step either way.
TEST(PlannerDecisions, AForceIsTracedWhereTheSearchUsesNoneOnlyWhenAsked) {
  ompl::RNG::setSeed(25);
  struct Seen {
    std::string decisions;
    std::size_t steps = 0, with_force = 0, charges_with_force = 0;
  };
  auto seen = [](const char* planner, const Params& params) {
    const std::string said = runInChild([=] {
      auto p = params;
      p.emplace_back("max_batches", "3");
      const auto run = tracedRun(shippedScene("dw-r4"), planner, 60.0, p);
      std::size_t steps = 0, with_force = 0, charges = 0;
      for (const auto& q : run->observer.queries) {
        for (const auto& st : q.steps) {
          ++steps;
          if (!st.resultant.empty()) ++with_force;
          for (const auto& c : st.charges) charges += !c.force.empty();
        }
      }
      return std::to_string(steps) + " " + std::to_string(with_force) + " " +
             std::to_string(charges) + "\n" + run->observer.text();
    });
    Seen s;
    std::istringstream in(said);
    in >> s.steps >> s.with_force >> s.charges_with_force;
    s.decisions = said.substr(said.find('\n') + 1);
    return s;
  };
  const Seen plain = seen("eit", {});
  const Seen asked = seen("eit", {{"trace_forces", "1"}});
  ASSERT_GT(plain.steps, 100u);
  EXPECT_EQ(plain.with_force, 0u);
  EXPECT_EQ(plain.charges_with_force, 0u);
  EXPECT_EQ(asked.steps, plain.steps);
  EXPECT_EQ(asked.with_force, asked.steps);
  EXPECT_GT(asked.charges_with_force, 0u);
  EXPECT_EQ(asked.decisions, plain.decisions);
  const Seen fdit = seen("fdit", {});
  EXPECT_EQ(fdit.with_force, fdit.steps);
}

// `variant` sets its rows when it is read: a row set after it wins, one set before it is
// overwritten.
TEST(PlannerDecisions, ARowSetAfterTheVariantWinsOneSetBeforeIsOverwritten) {
  ompl::RNG::setSeed(24);
  const std::string ref = decisions("dw-r4", "fdit", {{"variant", "reference"}}, "2");
  const std::string after =
      decisions("dw-r4", "fdit", {{"variant", "reference"}, {"use_k_nearest", "1"}}, "2");
  const std::string before =
      decisions("dw-r4", "fdit", {{"use_k_nearest", "1"}, {"variant", "reference"}}, "2");
  EXPECT_EQ(before, ref);
  EXPECT_NE(after, ref);
}

}  // namespace
}  // namespace fdit
