// Issue 22, finding 3: a trace's records must be of its header's run. Every reader checks the
// embedded scene against the header (dimension, bounds) and every batch against both: samples
// within the bounds, batch 0 first, with the scene's start as sample 0 and a goal as sample 1.

#include "fdit/common/input_error.h"
#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

// A 2-D run on [0, 1]^2 from (0.1, 0.2) to (0.9, 0.8).
Header unitHeader() {
  Header h;
  h.planner = "eit";
  h.dimension = 2;
  h.lower = {0, 0};
  h.upper = {1, 1};
  h.scene_yaml =
      "dimension: 2\nbounds: [0, 1]\nstart: [0.1, 0.2]\ngoal: {state: [0.9, 0.8], tolerance: "
      "0.01}\n";
  return h;
}

BatchEvent firstBatch(std::vector<double> start, std::vector<double> goal) {
  BatchEvent b;
  b.added = {{0, std::move(start), true}, {1, std::move(goal), true}};
  return b;
}

class RunFrameTest : public TraceTest {
 protected:
  // What reading a trace of `header` and `events` (each extension) says; "" when it reads.
  std::string errorOf(const Header& header, const std::vector<Event>& events) {
    std::string first;
    for (const std::string& ext : allExtensions()) {
      const std::string path = file("t" + ext);
      {
        TraceWriter w(path, header);
        for (const Event& e : events) w.write(e);
      }
      std::string what;
      try {
        readAll(path);
      } catch (const InputError& e) {
        what = e.message();
      }
      if (ext == allExtensions().front()) first = what;
      EXPECT_EQ(what.empty(), first.empty()) << ext << ": " << what;
    }
    return first;
  }
};

TEST_F(RunFrameTest, TheRunsOwnRecordsRead) {
  BatchEvent later;
  later.batch = 1;
  later.added = {{2, {0, 1}, false}, {3, {1, 0}, true}};  // the bounds are closed
  EXPECT_EQ(errorOf(unitHeader(), {firstBatch({0.1, 0.2}, {0.9, 0.8}), later}), "");
  // A goal state anywhere within the goal's tolerance.
  EXPECT_EQ(errorOf(unitHeader(), {firstBatch({0.1, 0.2}, {0.905, 0.8})}), "");
}

TEST_F(RunFrameTest, AStartOrGoalOfAnotherSceneIsRefused) {
  EXPECT_NE(errorOf(unitHeader(), {firstBatch({0.1, 0.15}, {0.9, 0.8})})
                .find("sample 0 (0.1, 0.15) is not the start (0.1, 0.2) of the embedded scene; "
                      "the records are not of this header's run"),
            std::string::npos);
  EXPECT_NE(errorOf(unitHeader(), {firstBatch({0.1, 0.2}, {0.9, 0.85})})
                .find("sample 1 (0.9, 0.85) is not within the goal tolerance 0.01 of the embedded "
                      "scene's goal (0.9, 0.8)"),
            std::string::npos);
  BatchEvent no_goal;
  no_goal.added = {{0, {0.1, 0.2}, true}};
  EXPECT_NE(errorOf(unitHeader(), {no_goal}).find("batch 0 holds no sample 1 (a goal)"),
            std::string::npos);
}

TEST_F(RunFrameTest, ASampleOrACentreOutsideTheBoundsIsRefused) {
  BatchEvent out;
  out.batch = 1;
  out.added = {{2, {0.5, 1.5}, true}};
  EXPECT_NE(errorOf(unitHeader(), {firstBatch({0.1, 0.2}, {0.9, 0.8}), out})
                .find("added[0] (sample 2) (0.5, 1.5) lies outside the header's bounds [0, 1] "
                      "along axis 1"),
            std::string::npos);
  QueryEvent q;
  q.vertex = 0;
  q.centre = {-0.5, 0.2};
  EXPECT_NE(errorOf(unitHeader(), {firstBatch({0.1, 0.2}, {0.9, 0.8}), q})
                .find("centre lies outside the header's bounds [0, 1] along axis 0"),
            std::string::npos);
}

TEST_F(RunFrameTest, ARunBeginsWithBatchZero) {
  QueryEvent q;
  q.vertex = 0;
  q.centre = {0.1, 0.2};
  EXPECT_NE(errorOf(unitHeader(), {q})
                .find("the first record is a query record of batch 0; a run begins with batch 0"),
            std::string::npos);
  BatchEvent b = firstBatch({0.1, 0.2}, {0.9, 0.8});
  b.batch = 3;
  EXPECT_NE(errorOf(unitHeader(), {b}).find("the first record is a batch record of batch 3"),
            std::string::npos);
}

TEST_F(RunFrameTest, AnEmbeddedSceneOfOtherBoundsThanTheHeadersIsRefused) {
  Header h = unitHeader();
  h.upper = {2, 1};
  try {
    TraceWriter w(file("t.jsonl"), h);
    w.write(firstBatch({0.1, 0.2}, {0.9, 0.8}));
    w.close();
    TraceReader reader(file("t.jsonl"));
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("header: the embedded scene's bounds of axis 0 are [0, "
                                         "1] but the header's are [0, 2]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fdit::trace
