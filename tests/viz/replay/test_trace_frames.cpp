// Frames rebuilt from a trace: the moments (batch, time, query, final) hold exactly the state
// the records describe, and a trace that lacks a moment, or whose scene cannot be rebuilt, is
// one clear message. A truncated trace still gives frames, with a warning.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"
#include "fdit/trace/replay.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"
#include "support/known_frames.h"
#include "support/known_trace.h"
#include "support/read_file.h"

namespace fdit::viz {
namespace {

bool holds(const SliceFrame& f, trace::SampleId id) {
  return std::any_of(f.samples.begin(), f.samples.end(),
                     [id](const FrameSample& s) { return s.id == id; });
}

template <class E>
std::string messageOf(const std::function<void()>& work) {
  try {
    work();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

class TraceFramesTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    path_ = test::outputPath("known" + GetParam());
    records_ = test::writeKnownTrace(path_);
  }
  std::string path_;
  std::uint64_t records_ = 0;
};

TEST_P(TraceFramesTest, AQueryMomentIsTheStateBeforeItPlusTheQuery) {
  TraceFrames frames(path_);
  EXPECT_TRUE(frames.warnings().empty());
  const SliceFrame f = frames.frame(Moment::atQuery(test::kKnownQuery, 0));
  const SliceFrame known = test::knownCorridor();
  EXPECT_EQ(f.samples.size(), known.samples.size());
  for (const auto& s : known.samples) EXPECT_TRUE(holds(f, s.id)) << s.id;
  ASSERT_TRUE(f.query);
  EXPECT_EQ(f.query->vertex, 2u);
  EXPECT_EQ(f.query->steps[0].charges.size(), test::kValidCharges + test::kInvalidCharges);
  EXPECT_TRUE(f.tree.empty());  // the tree grows after this query
  EXPECT_TRUE(f.path.empty());
  EXPECT_EQ(f.batch, 1u);
  // The scene's walls and ends come from the trace's embedded scene.
  EXPECT_EQ(f.obstacles.size(), 2u);
  EXPECT_EQ(f.start, known.start);
  EXPECT_EQ(f.goal, known.goal);
}

TEST_P(TraceFramesTest, BatchMomentsPruneAndAdd) {
  TraceFrames frames(path_);
  const SliceFrame after1 = frames.frame(Moment::afterBatch(1));
  EXPECT_TRUE(holds(after1, test::kPrunedInBatch2));
  EXPECT_FALSE(holds(after1, test::kAddedInBatch2));
  EXPECT_EQ(after1.tree.size(), 4u);
  EXPECT_EQ(after1.path, (std::vector<trace::SampleId>{0, 2, 23, 1}));
  EXPECT_TRUE(std::isfinite(after1.best_cost));
  const SliceFrame after2 = frames.frame(Moment::afterBatch(2));
  EXPECT_FALSE(holds(after2, test::kPrunedInBatch2));
  EXPECT_TRUE(holds(after2, test::kAddedInBatch2));
  EXPECT_EQ(after2.batch, 2u);
  const SliceFrame start = frames.frame(Moment::afterBatch(0));
  EXPECT_EQ(start.samples.size(), 2u);  // start and goal only
}

TEST_P(TraceFramesTest, TimeMomentsStopBeforeTheFirstLaterTimedRecord) {
  TraceFrames frames(path_);
  const SliceFrame before_solution = frames.frame(Moment::atTime(0.02));
  EXPECT_TRUE(before_solution.path.empty());
  EXPECT_EQ(before_solution.tree.size(), 4u);  // tree adds carry no time: they precede 0.03
  EXPECT_EQ(before_solution.time, 0.02);
  const SliceFrame solved = frames.frame(Moment::atTime(0.04));
  EXPECT_EQ(solved.path.size(), 4u);
  EXPECT_TRUE(holds(solved, test::kPrunedInBatch2));
  const SliceFrame last = frames.frame(Moment::final());
  EXPECT_FALSE(holds(last, test::kPrunedInBatch2));
  // A run with a batch limit repeats on any machine but for its clocks: its figures say none.
  EXPECT_FALSE(last.time.has_value());
  EXPECT_FALSE(frames.frame(Moment::afterBatch(1)).time.has_value());
}

TEST_P(TraceFramesTest, OnlyARunWithoutABatchLimitShowsItsClock) {
  const std::string timed = test::outputPath("timed" + GetParam());
  test::writeKnownTrace(timed, 0);
  TraceFrames frames(timed);
  EXPECT_EQ(frames.frame(Moment::final()).time, 0.06);
  EXPECT_EQ(frames.frame(Moment::afterBatch(1)).time, 0.03);  // its solution, the last timed record
}

TEST_P(TraceFramesTest, MissingMomentsNameWhatTheTraceHas) {
  TraceFrames frames(path_);
  const std::string no_query = messageOf<UsageError>([&] { frames.frame(Moment::atQuery(9, 0)); });
  EXPECT_NE(no_query.find("has no query 9"), std::string::npos) << no_query;
  EXPECT_NE(no_query.find("5..6"), std::string::npos) << no_query;
  const std::string no_step =
      messageOf<UsageError>([&] { frames.frame(Moment::atQuery(test::kLaterQuery, 2)); });
  EXPECT_NE(no_step.find("2 refinement steps (0..1), so no step 2"), std::string::npos) << no_step;
  const std::string no_batch = messageOf<UsageError>([&] { frames.frame(Moment::afterBatch(3)); });
  EXPECT_NE(no_batch.find("no batch 3; its batches are 0..2"), std::string::npos) << no_batch;
  const std::string negative = messageOf<UsageError>([&] { frames.frame(Moment::atTime(-1)); });
  EXPECT_NE(negative.find("0 or more seconds"), std::string::npos) << negative;
}

TEST_P(TraceFramesTest, PickRulesFindTheRefinedQuery) {
  TraceFrames frames(path_);
  EXPECT_EQ(pickQuery(frames.trace(), PickRule::kFirstRefined), test::kLaterQuery);
  EXPECT_EQ(pickQuery(frames.trace(), PickRule::kMostSteps), test::kLaterQuery);
  EXPECT_EQ(pickQuery(frames.trace(), PickRule::kMaxPhiDrop), test::kLaterQuery);
}

TEST_P(TraceFramesTest, FramesThroughAKeptIndexEqualFramesOfAFreshScan) {
  // The moments a viewer jumps between, out of order, from one TraceFrames whose index was
  // read from the file beside the trace, against a fresh scan for each moment.
  std::filesystem::last_write_time(
      path_, std::filesystem::file_time_type::clock::now() - std::chrono::minutes(1));
  { TraceFrames build(path_); }
  TraceFrames kept(path_);
  ASSERT_TRUE(kept.trace().indexFromFile());
  const std::vector<Moment> moments = {Moment::final(),
                                       Moment::atQuery(test::kLaterQuery, 1),
                                       Moment::afterBatch(0),
                                       Moment::atTime(0.04),
                                       Moment::atQuery(test::kKnownQuery, 0),
                                       Moment::afterBatch(2),
                                       Moment::atTime(0.02),
                                       Moment::afterBatch(1),
                                       Moment::atTime(100)};
  const auto text = [](const SliceFrame& f) {
    std::ostringstream o;
    o << f.batch << " " << f.best_cost << " " << f.time.value_or(-1) << " " << f.step << " q"
      << (f.query ? static_cast<long>(f.query->query) : -1) << "\n";
    for (const auto& s : f.samples) {
      o << s.id << (s.valid ? "v" : "i");
      for (double x : s.x) o << " " << x;
      o << "\n";
    }
    for (const auto& e : f.tree) o << e.parent << "-" << e.child << " ";
    for (auto id : f.path) o << id << ">";
    return o.str();
  };
  for (const Moment& m : moments) {
    TraceFrames fresh(path_, trace::IndexCache::kMemory);
    EXPECT_EQ(text(kept.frame(m)), text(fresh.frame(m))) << m.describe();
  }
}

TEST_P(TraceFramesTest, SamplesViewTheRecordedPointsAndOutliveTheReplay) {
  // The frame's samples view one array the replay handed over; against a replay of every
  // record that copies each point (replayUntil), they hold the same points, in the same order,
  // and a copy of the frame keeps them after the TraceFrames and the first frame are gone.
  std::optional<SliceFrame> copy;
  for (const Moment& m : {Moment::afterBatch(1), Moment::final()}) {
    trace::IndexedTrace t(path_, trace::IndexCache::kMemory);
    trace::ReplayState copied;
    const std::uint64_t stop =
        m.kind == Moment::Kind::kFinal ? t.index().records() : t.index().batchEntries()[2].seq;
    trace::TraceReader reader(path_);  // from its first record, as readers always did
    trace::replayUntil(reader, copied, [stop](const trace::RecordKey& k) { return k.seq >= stop; });
    std::vector<std::pair<trace::SampleId, std::vector<double>>> expected;
    for (const trace::SampleState& s : copied.samples()) {
      if (s.alive) expected.emplace_back(s.id, copied.point(s).vector());
    }
    {
      TraceFrames frames(path_);
      const SliceFrame f = frames.frame(m);
      ASSERT_EQ(f.samples.size(), expected.size()) << m.describe();
      ASSERT_TRUE(f.points);
      for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(f.samples[i].id, expected[i].first);
        EXPECT_EQ(f.samples[i].x.vector(), expected[i].second) << "sample " << expected[i].first;
        EXPECT_GE(f.samples[i].x.data(), f.points->data());
        EXPECT_LE(f.samples[i].x.end(), f.points->data() + f.points->size());
      }
      copy = f;
    }
    ASSERT_EQ(copy->samples.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(copy->samples[i].x.vector(), expected[i].second) << "sample " << expected[i].first;
    }
    EXPECT_NO_THROW(validateFrame(*copy));
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, TraceFramesTest,
                         ::testing::Values(".jsonl", ".fdtrace", ".fdtrace.zst"),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param.substr(1);
                           std::replace(n.begin(), n.end(), '.', '_');
                           return n;
                         });

TEST(TraceFramesTruncated, DrawsWhatTheWholeRecordsHoldAndWarns) {
  const std::string whole = test::outputPath("whole.jsonl"), cut = test::outputPath("cut.jsonl");
  test::writeKnownTrace(whole);
  const std::string bytes = slurp(whole);
  // Cut inside the second batch's record: batch 2 and what follows are gone.
  const auto at = bytes.find("\"batch\",\"seq\":8");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, at + 40);
  TraceFrames frames(cut);
  ASSERT_EQ(frames.warnings().size(), 1u);
  EXPECT_NE(frames.warnings()[0].find("truncated"), std::string::npos);
  const SliceFrame last = frames.frame(Moment::final());
  EXPECT_TRUE(holds(last, test::kPrunedInBatch2));  // the pruning batch was cut off
  EXPECT_EQ(last.path.size(), 4u);
  const std::string later =
      messageOf<UsageError>([&] { frames.frame(Moment::atQuery(test::kLaterQuery, 0)); });
  EXPECT_NE(later.find("(the trace is truncated)"), std::string::npos) << later;
}

TEST(TraceFramesScene, ATraceWhoseSceneCannotBeRebuiltSaysSo) {
  const std::string whole = test::outputPath("scene.jsonl"), bad = test::outputPath("bad.jsonl");
  test::writeKnownTrace(whole);
  std::string bytes = slurp(whole);
  // The embedded scene loses its dimension: it no longer loads.
  const auto at = bytes.find("dimension: 2");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 12, "dimensions: 2");
  std::ofstream(bad, std::ios::binary) << bytes;
  const std::string message = messageOf<InputError>([&] { TraceFrames frames(bad); });
  EXPECT_NE(message.find(bad), std::string::npos) << message;
  EXPECT_NE(message.find("the scene embedded in the trace cannot be rebuilt"), std::string::npos)
      << message;
  EXPECT_NE(message.find("dimensions"), std::string::npos) << message;
}

}  // namespace
}  // namespace fdit::viz
