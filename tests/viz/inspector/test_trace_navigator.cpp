// The inspector's state moves (TraceNavigator, pressKey) on the known trace, whose queries are
// 5 (batch 1, one step) and 6 (batch 2, two steps, chosen 1), and on a real planner run, where
// walking step by step must visit every step the run counts and "next refined" must agree with
// reading every query.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "fdit/common/usage_error.h"
#include "fdit/viz/inspector/inspect_options.h"
#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/trace_navigator.h"
#include "support/known_trace.h"
#include "support/run_command.h"

namespace fdit::viz {
namespace {

using test::kKnownQuery;
using test::kLaterQuery;

bool isQuery(const InspectorState& s, std::uint64_t query, std::size_t step) {
  return s.moment.kind == Moment::Kind::kQuery && s.moment.query == query && s.moment.step == step;
}

bool isBatch(const InspectorState& s, std::uint32_t batch) {
  return s.moment.kind == Moment::Kind::kBatch && s.moment.batch == batch;
}

class KnownTraceMoves : public ::testing::Test {
 protected:
  void SetUp() override {
    test::writeKnownTrace(path_);
    session_ = std::make_unique<InspectorSession>(path_);
  }
  TraceNavigator& nav() { return session_->navigator(); }

  std::string path_ = test::outputPath("navigator-known.jsonl");
  std::unique_ptr<InspectorSession> session_;
  InspectorState s;
};

TEST_F(KnownTraceMoves, QueriesAndBatchesAreTheTracesOwn) {
  EXPECT_EQ(nav().queries(), (std::vector<std::uint64_t>{kKnownQuery, kLaterQuery}));
  EXPECT_EQ(nav().batches(), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(nav().position(kLaterQuery), 1u);
  EXPECT_FALSE(nav().position(7));
  EXPECT_EQ(nav().summary(kLaterQuery).steps, 2u);
  EXPECT_EQ(nav().summary(kLaterQuery).chosen_step, 1u);
  EXPECT_EQ(nav().summary(kLaterQuery).batch, 2u);
  EXPECT_FALSE(nav().summary(kKnownQuery).refined());
}

TEST_F(KnownTraceMoves, ANamedQueryStartsAtItsChosenStepAndAnUnknownOneIsAUsageError) {
  nav().toQuery(s, kLaterQuery);
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  nav().toQuery(s, kLaterQuery, 0);
  EXPECT_TRUE(isQuery(s, kLaterQuery, 0));
  EXPECT_THROW(nav().toQuery(s, 99), UsageError);
  EXPECT_TRUE(isQuery(s, kLaterQuery, 0));  // unchanged
}

TEST_F(KnownTraceMoves, NextAndPreviousQueryStopAtTheEnds) {
  nav().toQuery(s, kKnownQuery);
  EXPECT_FALSE(nav().previousQuery(s));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  EXPECT_TRUE(nav().nextQuery(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  EXPECT_FALSE(nav().nextQuery(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  EXPECT_FALSE(nav().lastQuery(s));
  EXPECT_TRUE(nav().firstQuery(s));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  EXPECT_FALSE(nav().firstQuery(s));
}

TEST_F(KnownTraceMoves, StepsRunOnIntoTheNeighbouringQueries) {
  nav().toQuery(s, kKnownQuery);
  EXPECT_TRUE(nav().nextStep(s));  // query 5 has one step: on to 6's first
  EXPECT_TRUE(isQuery(s, kLaterQuery, 0));
  EXPECT_TRUE(nav().nextStep(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  EXPECT_FALSE(nav().nextStep(s));
  EXPECT_TRUE(nav().previousStep(s));
  EXPECT_TRUE(nav().previousStep(s));  // back into query 5, at its last step
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  EXPECT_FALSE(nav().previousStep(s));
}

TEST_F(KnownTraceMoves, FromABatchTheNextQueryIsTheFirstAfterItAndThePreviousTheLastInIt) {
  nav().toBatch(s, 0);
  EXPECT_FALSE(nav().previousQuery(s));
  EXPECT_TRUE(nav().nextQuery(s));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  nav().toBatch(s, 1);
  EXPECT_TRUE(nav().nextQuery(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  nav().toBatch(s, 1);
  EXPECT_TRUE(nav().previousQuery(s));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  nav().toFinal(s);
  EXPECT_FALSE(nav().nextQuery(s));
  EXPECT_TRUE(nav().previousQuery(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
}

TEST_F(KnownTraceMoves, RefinedQueriesSkipTheOnesWithOneStep) {
  nav().toBatch(s, 0);
  EXPECT_TRUE(nav().nextRefinedQuery(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));  // 5 has a single step
  EXPECT_FALSE(nav().nextRefinedQuery(s));
  EXPECT_FALSE(nav().previousRefinedQuery(s));
  nav().toFinal(s);
  EXPECT_TRUE(nav().previousRefinedQuery(s));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  EXPECT_TRUE(nav().pick(s, PickRule::kMostSteps));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
}

TEST_F(KnownTraceMoves, BatchMovesGoFromAQueryToTheBatchesAroundIt) {
  nav().toQuery(s, kLaterQuery);  // in batch 2
  EXPECT_TRUE(nav().nextBatch(s));
  EXPECT_TRUE(isBatch(s, 2));
  EXPECT_FALSE(nav().nextBatch(s));
  nav().toQuery(s, kLaterQuery);
  EXPECT_TRUE(nav().previousBatch(s));
  EXPECT_TRUE(isBatch(s, 1));
  EXPECT_TRUE(nav().previousBatch(s));
  EXPECT_TRUE(isBatch(s, 0));
  EXPECT_FALSE(nav().previousBatch(s));
  nav().toFinal(s);
  EXPECT_TRUE(nav().previousBatch(s));
  EXPECT_TRUE(isBatch(s, 2));
}

TEST_F(KnownTraceMoves, KeysAreTheMovesTheInspectorSays) {
  nav().toQuery(s, kKnownQuery);
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kRight));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 0));
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kLeft));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kDown));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kUp));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kPageDown));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
  EXPECT_FALSE(pressKey(nav(), s, InspectorKey::kPageUp));
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kHome));
  EXPECT_TRUE(isQuery(s, kKnownQuery, 0));
  EXPECT_TRUE(pressKey(nav(), s, InspectorKey::kEnd));
  EXPECT_TRUE(isQuery(s, kLaterQuery, 1));
}

TEST_F(KnownTraceMoves, TheSessionsFrameFollowsTheStateAndRefusesAStepPastTheQuerys) {
  nav().toQuery(s, kLaterQuery, 0);
  const SliceFrame& f = session_->frame(s);
  ASSERT_TRUE(f.query);
  EXPECT_EQ(f.query->query, kLaterQuery);
  EXPECT_EQ(f.step, 0u);
  s.moment.step = 1;
  EXPECT_EQ(session_->frame(s).step, 1u);
  s.moment.step = 2;
  EXPECT_THROW(session_->frame(s), UsageError);
}

TEST_F(KnownTraceMoves, TheMomentAskedForIsReplayedOnceForTheFirstFrame) {
  InspectOptions o;
  o.trace = path_;
  o.query = kLaterQuery;  // two steps, chosen 1: the state shows the chosen one
  const InspectorState start = initialState(o, *session_);
  EXPECT_EQ(session_->replays(), 1u);  // the check's replay, handed to the session
  EXPECT_TRUE(isQuery(start, kLaterQuery, 1));
  const SliceFrame& shown = session_->frame(start);
  EXPECT_EQ(session_->replays(), 1u) << "the first frame replayed the moment again";
  const SliceFrame replayed = session_->frames().frame(start.moment);
  ASSERT_TRUE(shown.query);
  EXPECT_EQ(shown.query->query, kLaterQuery);
  EXPECT_EQ(shown.step, 1u);
  EXPECT_EQ(shown.batch, replayed.batch);
  ASSERT_EQ(shown.samples.size(), replayed.samples.size());
  for (std::size_t i = 0; i < shown.samples.size(); ++i) {
    EXPECT_EQ(shown.samples[i].id, replayed.samples[i].id);
  }
  EXPECT_EQ(shown.tree.size(), replayed.tree.size());
  // Another moment replays as before.
  InspectorState other = start;
  nav().toBatch(other, 0);
  session_->frame(other);
  EXPECT_EQ(session_->replays(), 2u);
}

// A real FDIT* run on the corridor.
class PlannerTraceMoves : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = new std::string(
        test::outputPath("navigator-corridor-" + std::to_string(getpid()) + ".fdtrace"));
    const auto r = runCommand(fditCommand(
        "plan --scene scenes/corridor-2d.yaml --planner fdit --seed 5 --batches 2 --time 30 "
        "--set samples_per_batch=80 --trace " +
        *path_));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(*path_);
    delete path_;
  }
  static std::string* path_;
};
std::string* PlannerTraceMoves::path_ = nullptr;

TEST_F(PlannerTraceMoves, WalkingStepByStepVisitsEveryRecordedStepOnce) {
  InspectorSession session(*path_);
  TraceNavigator& nav = session.navigator();
  ASSERT_TRUE(session.run().end);
  InspectorState s;
  ASSERT_TRUE(nav.firstQuery(s));
  s.moment.step = 0;
  std::uint64_t visited = 1;
  while (nav.nextStep(s)) ++visited;
  // The planner counts a query's first step as the query and the rest as refinements.
  const auto& end = *session.run().end;
  EXPECT_EQ(visited, end.queries + end.refinement_steps);
  EXPECT_TRUE(isQuery(s, nav.queries().back(), nav.summary(nav.queries().back()).steps - 1));
}

TEST_F(PlannerTraceMoves, NextRefinedAgreesWithReadingEveryQuery) {
  InspectorSession session(*path_);
  TraceNavigator& nav = session.navigator();
  std::vector<std::uint64_t> refined;
  for (const std::uint64_t q : nav.queries()) {
    if (session.frames().query(q).steps.size() > 1) refined.push_back(q);
  }
  ASSERT_GE(refined.size(), 2u) << "the run should refine some queries";
  std::vector<std::uint64_t> found;
  InspectorState s;
  nav.toBatch(s, 0);
  while (nav.nextRefinedQuery(s)) found.push_back(s.moment.query);
  EXPECT_EQ(found, refined);
  std::vector<std::uint64_t> back;
  nav.toFinal(s);
  while (nav.previousRefinedQuery(s)) back.insert(back.begin(), s.moment.query);
  EXPECT_EQ(back, refined);
}

}  // namespace
}  // namespace fdit::viz
