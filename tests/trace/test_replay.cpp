// ReplayState rebuilds what a renderer draws, and refuses events that contradict it.

#include <cmath>

#include "fdit/trace/replay.h"
#include "fdit/trace/trace_index.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

Record rec(std::uint64_t seq, Event e) {
  return {seq, std::move(e)};
}

BatchEvent batch(std::uint32_t b, std::vector<SampleId> pruned, std::vector<Sample> added) {
  BatchEvent e;
  e.batch = b;
  e.pruned = std::move(pruned);
  e.added = std::move(added);
  e.wall_time = 0.1 * b;
  return e;
}

TreeEvent tree(TreeEvent::Kind kind, SampleId parent, SampleId child, double cost,
               SampleId old_parent = kNoSample) {
  TreeEvent t;
  t.kind = kind;
  t.parent = parent;
  t.child = child;
  t.old_parent = old_parent;
  t.edge_cost = cost;
  t.cost_to_come = cost;
  return t;
}

TEST(Replay, KeepsSamplesTreeAndBestSolution) {
  using K = TreeEvent::Kind;
  ReplayState s;
  s.apply(rec(
      0,
      batch(
          0, {},
          {{0, {0, 0}, true}, {1, {1, 1}, true}, {2, {0.5, 0.5}, false}, {3, {0.2, 0.8}, true}})));
  EXPECT_EQ(s.samples().size(), 4u);
  EXPECT_FALSE(s.sample(2)->valid);
  s.apply(rec(1, tree(K::kAdd, 0, 3, 0.8)));
  s.apply(rec(2, tree(K::kAdd, 3, 1, 0.8)));
  EXPECT_EQ(s.treeSize(), 3u);
  EXPECT_EQ(s.sample(1)->parent, 3u);
  SolutionEvent sol{0, 0, 0.05, 1.6, true, {0, 3, 1}};
  s.apply(rec(3, sol));
  s.apply(rec(4, tree(K::kRewire, 0, 1, 1.4, 3)));
  SolutionEvent better{0, 0, 0.07, 1.4, false, {0, 1}};
  s.apply(rec(5, better));
  SolutionEvent worse{0, 0, 0.08, 1.5, false, {0, 3, 1}};
  s.apply(rec(6, worse));
  EXPECT_EQ(s.sample(1)->parent, 0u);
  EXPECT_DOUBLE_EQ(s.sample(1)->cost_to_come, 1.4);
  ASSERT_TRUE(s.best());
  EXPECT_DOUBLE_EQ(s.best()->cost, 1.4);
  EXPECT_EQ(s.best()->path, (std::vector<SampleId>{0, 1}));
  EXPECT_EQ(s.solutions().size(), 3u);
  s.apply(rec(7, tree(K::kInvalidEdge, 3, 2, 0)));
  EXPECT_EQ(s.invalidEdges().size(), 1u);
  s.apply(rec(8, tree(K::kPrune, 0, 3, 0)));
  EXPECT_FALSE(s.inTree(3));
  EXPECT_EQ(s.treeEdges(), (std::vector<std::pair<SampleId, SampleId>>{{0, 1}}));
  s.apply(rec(9, batch(1, {2, 3}, {{4, {0.9, 0.1}, true}})));
  EXPECT_EQ(s.batch(), 1u);
  EXPECT_FALSE(s.sample(3)->alive);
  EXPECT_EQ(s.sample(3)->batch_pruned, 1u);
  EXPECT_EQ(s.aliveCount(), 3u);
  EXPECT_DOUBLE_EQ(s.wallTime(), 0.1);
  EXPECT_EQ(s.records(), 10u);
}

std::vector<double> pointOf(const ReplayState& s, SampleId id) {
  return s.point(*s.sample(id)).vector();
}

// Copies of a state share its points (a checkpoint costs its samples, not their points); a copy
// that adds the points the others hold next shares those too, one that adds others gets an
// array of its own, and no state's points ever change under it.
TEST(Replay, CopiesShareThePointsAndNoneSeesAnothersChange) {
  ReplayState base;
  base.reserve(8, 64);  // room to add in place
  base.apply(rec(0, batch(0, {}, {{0, {0, 0}, true}, {1, {1, 1}, true}})));
  const double* const before = base.points()->data();
  ReplayState ahead = base;
  EXPECT_EQ(ahead.points(), base.points());  // shared, not copied
  ahead.apply(rec(1, batch(1, {}, {{2, {0.25, 0.5}, true}})));
  EXPECT_EQ(ahead.points(), base.points()) << "the furthest state adds in place";
  // Another copy of base replays the same record: it shares the point ahead added.
  ReplayState same = base;
  same.apply(rec(1, batch(1, {}, {{2, {0.25, 0.5}, true}})));
  EXPECT_EQ(same.points(), base.points());
  EXPECT_EQ(pointOf(same, 2), (std::vector<double>{0.25, 0.5}));
  // A copy that adds another point there (bitwise: -0 is not 0) gets its own array.
  ReplayState other = base;
  other.apply(rec(1, batch(1, {}, {{7, {-0.0, 0.5}, false}})));
  EXPECT_NE(other.points(), base.points());
  EXPECT_TRUE(std::signbit(pointOf(other, 7)[0]));
  EXPECT_EQ(pointOf(other, 0), (std::vector<double>{0, 0}));
  EXPECT_EQ(pointOf(ahead, 2), (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(pointOf(same, 2), (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(base.points()->data(), before) << "a shared array is never regrown";
  EXPECT_EQ(pointOf(base, 1), (std::vector<double>{1, 1}));
  // Many more points than the array has room for: the adding state moves, the others stay.
  const std::vector<double> base_points(base.points()->begin(), base.points()->begin() + 4);
  for (SampleId id = 10; id < 2000; ++id) {
    ahead.apply(rec(id, batch(2, {}, {{id, {0.001 * id, 0.5}, true}})));
  }
  EXPECT_EQ(pointOf(ahead, 1999), (std::vector<double>{1.999, 0.5}));
  EXPECT_EQ(pointOf(ahead, 2), (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(std::vector<double>(base.points()->begin(), base.points()->begin() + 4), base_points);
  EXPECT_EQ(pointOf(same, 2), (std::vector<double>{0.25, 0.5}));
}

TEST(Replay, RefusesEventsThatContradictTheState) {
  using K = TreeEvent::Kind;
  auto fresh = [] {
    ReplayState s;
    s.apply(rec(0, batch(0, {}, {{0, {0}, true}, {1, {1}, true}, {2, {0.5}, true}})));
    s.apply(rec(1, tree(K::kAdd, 0, 2, 0.5)));
    s.apply(rec(2, batch(1, {1}, {})));
    return s;
  };
  const std::vector<std::pair<Event, std::string>> bad = {
      {batch(2, {}, {{2, {0.1}, true}}), "added sample 2 was already added in batch 0"},
      {batch(2, {7}, {}), "pruned sample 7 is a sample no batch added"},
      {batch(2, {1}, {}), "pruned sample 1 was pruned in batch 1"},
      {tree(K::kAdd, 0, 1, 1), "tree child 1 was pruned in batch 1"},
      {tree(K::kAdd, 0, 2, 1), "add: child 2 is already in the tree (parent 0)"},
      {tree(K::kRewire, 2, 0, 1, 1), "rewire: child 0 has parent none, not old_parent 1"},
      {tree(K::kPrune, 0, 9, 1), "tree child 9 is a sample no batch added"},
      {SolutionEvent{0, 1, 0, 1, true, {0, 5}}, "path vertex 5 is a sample no batch added"},
  };
  for (const auto& [event, message] : bad) {
    ReplayState s = fresh();
    try {
      s.apply(rec(3, event));
      ADD_FAILURE() << "accepted: " << message;
    } catch (const ReplayError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  QueryEvent q;
  q.vertex = 2;
  q.neighbours = {1};
  ReplayState s = fresh();
  EXPECT_THROW(s.apply(rec(3, q)), ReplayError);
}

// A charge may be a sample the graph pruned (a pool of every drawn sample keeps it); it must
// still be a sample some batch added. Neighbours must be alive.
TEST(Replay, ChargesMayNameAPrunedSampleButNotAnUnknownOne) {
  ReplayState s;
  s.apply(rec(0, batch(0, {}, {{0, {0}, true}, {1, {1}, true}, {2, {0.5}, true}})));
  s.apply(rec(1, batch(1, {1}, {})));
  QueryEvent q;
  q.vertex = 2;
  q.steps.emplace_back();
  q.steps[0].charges.push_back({1, 1, 0.5, 0.5, {}});
  EXPECT_NO_THROW(s.apply(rec(2, q)));
  q.steps[0].charges[0].id = 9;
  EXPECT_THROW(s.apply(rec(3, q)), ReplayError);
}

TEST_F(TraceTest, ReplayUntilStopsBeforeTheAskedRecord) {
  auto spec = smallSpec();
  spec.batches = 4;
  writeSynthetic("t.fdtrace.zst", spec);
  IndexedTrace trace(file("t.fdtrace.zst"));
  trace.seekSeq(0);
  ReplayState upTo2;
  replayUntil(trace.reader(), upTo2, [](const RecordKey& k) { return k.batch >= 2; });
  EXPECT_EQ(upTo2.batch(), 1u);
  EXPECT_EQ(upTo2.queries(), 6u);  // the queries of batches 0 and 1
  // The reader stands at the first record of batch 2.
  Record r;
  ASSERT_TRUE(trace.reader().next(r));
  EXPECT_EQ(std::get<BatchEvent>(r.event).batch, 2u);

  trace.seekSeq(0);
  ReplayState all;
  const auto n = replayUntil(
      trace.reader(), all, [](const RecordKey&) { return false; }, true);
  EXPECT_EQ(n, trace.index().records());
  ASSERT_TRUE(all.end());
  EXPECT_EQ(all.queries(), all.end()->queries);
  ASSERT_TRUE(all.best());
  EXPECT_DOUBLE_EQ(all.best()->cost, all.end()->best_cost);
}

}  // namespace
}  // namespace fdit::trace
