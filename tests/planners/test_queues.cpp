#include <gtest/gtest.h>

#include <limits>

#include "fdit/planners/informed/edge_memory.h"
#include "fdit/planners/informed/forward_queue.h"
#include "fdit/planners/informed/reverse_queue.h"

namespace fdit::planners {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ForwardQueue, EffortFirstUntilSolvedThenLowestBound) {
  ForwardQueue q;
  q.insertOrUpdate({0, 1}, {3.0, 50});
  q.insertOrUpdate({0, 2}, {2.0, 90});
  q.insertOrUpdate({0, 3}, {4.0, 10});
  q.insertOrUpdate({0, 4}, {2.5, 10});
  // Infinite suboptimality: least effort, ties by lower bound.
  EXPECT_EQ(q.front(kInf).target, 4u);
  // Factor 1: the lowest lower bound.
  EXPECT_EQ(q.front(1.0).target, 2u);
  // Factor 1.4: least effort among lower bounds below 1.4 * 2.0 = 2.8 (edges 2 and 4).
  EXPECT_EQ(q.front(1.4).target, 4u);
  EXPECT_DOUBLE_EQ(q.minLowerBound(), 2.0);
  EXPECT_EQ(q.pop(1.0).target, 2u);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_DOUBLE_EQ(q.minLowerBound(), 2.5);
}

TEST(ForwardQueue, UpdatesReorderAndTiesAreDeterministic) {
  ForwardQueue q;
  q.insertOrUpdate({5, 1}, {1.0, 7});
  q.insertOrUpdate({3, 1}, {1.0, 7});
  EXPECT_EQ(q.front(1.0).source, 3u);  // equal keys: smaller (source, target) first
  EXPECT_TRUE(q.updateIfQueued({3, 1}, {1.5, 7}));
  EXPECT_EQ(q.front(1.0).source, 5u);
  EXPECT_FALSE(q.updateIfQueued({9, 9}, {0.0, 0}));
  q.insertOrUpdate({5, 1}, {2.0, 1});  // insertOrUpdate of a queued edge updates it
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(q.front(kInf).source, 5u);
  q.erase({5, 1});
  EXPECT_FALSE(q.contains({5, 1}));
  EXPECT_EQ(q.edges().size(), 1u);
  q.clear();
  EXPECT_TRUE(q.empty());
  EXPECT_EQ(q.minLowerBound(), kInf);
}

TEST(ReverseQueue, OrdersBySolutionCostThenCostToGoThenEffort) {
  ReverseQueue q;
  q.insertOrUpdate({1, 2}, {2.0, 1.0, 5});
  q.insertOrUpdate({1, 3}, {2.0, 0.5, 9});
  q.insertOrUpdate({1, 4}, {2.0, 0.5, 3});
  q.insertOrUpdate({1, 5}, {1.0, 0.9, 99});
  EXPECT_DOUBLE_EQ(q.minSolutionCost(), 1.0);
  EXPECT_EQ(q.pop().target, 5u);
  EXPECT_EQ(q.pop().target, 4u);
  q.insertOrUpdate({1, 2}, {0.5, 0.5, 0});  // update moves it to the front
  EXPECT_EQ(q.pop().target, 2u);
  EXPECT_EQ(q.pop().target, 3u);
  EXPECT_TRUE(q.empty());
}

TEST(EdgeMemory, IsSymmetric) {
  EdgeMemory m;
  m.whitelist(3, 7);
  EXPECT_TRUE(m.isWhitelisted(7, 3));
  m.blacklist(9, 2);
  EXPECT_TRUE(m.isBlacklisted(2, 9));
  EXPECT_FALSE(m.isWhitelisted(2, 9));
  m.setPerformedChecks(4, 1, 3);
  EXPECT_EQ(m.performedChecks(1, 4), 3u);
  EXPECT_EQ(m.performedChecks(1, 5), 0u);
}

}  // namespace
}  // namespace fdit::planners
