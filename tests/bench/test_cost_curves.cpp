// The statistics of the benchmark plots: a run's cost at a time, the median's order-statistic
// interval, the curves over several runs, and benchmark run lines read back.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "fdit/bench/bench_record.h"
#include "fdit/bench/cost_curves.h"
#include "fdit/common/input_error.h"

namespace fdit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(CostCurves, ARunsCostIsItsLastSolutionSoFar) {
  const bench::SolutionHistory run = {{0.1, 5}, {0.5, 3}};
  EXPECT_EQ(bench::costAt(run, 0.05), kInf);
  EXPECT_EQ(bench::costAt(run, 0.1), 5);
  EXPECT_EQ(bench::costAt(run, 0.4), 5);
  EXPECT_EQ(bench::costAt(run, 2), 3);
  EXPECT_EQ(bench::costAt({}, 2), kInf);
}

TEST(CostCurves, TheMediansIntervalComesFromTheBinomialTails) {
  // By hand: P(B <= 3) = 1351 / 2^20 = 0.0013 <= 0.005 < P(B <= 4) = 0.0059 for n = 20, so
  // the 99 % interval is [x_(4), x_(17)] (1-based); for n = 100 it is [x_(37), x_(64)].
  EXPECT_EQ(bench::medianInterval(20, 0.99), std::make_pair(std::size_t{3}, std::size_t{16}));
  EXPECT_EQ(bench::medianInterval(100, 0.99), std::make_pair(std::size_t{36}, std::size_t{63}));
  // At 95 % for n = 20: P(B <= 5) = 0.0207 <= 0.025 < P(B <= 6) = 0.0577: [x_(6), x_(15)].
  EXPECT_EQ(bench::medianInterval(20, 0.95), std::make_pair(std::size_t{5}, std::size_t{14}));
  EXPECT_FALSE(bench::medianInterval(5, 0.99));  // 2 / 32 misses already: too few runs
}

TEST(CostCurves, TheMedianCountsUnsolvedRunsAsInfinite) {
  std::vector<double> odd = {3, kInf, 1};
  const bench::MedianEstimate m = bench::medianWithInterval(odd, 0.99);
  EXPECT_EQ(m.median, 3);
  EXPECT_EQ(m.lower, 3);  // too few for an interval: it collapses onto the median
  std::vector<double> half = {1, 2, kInf, kInf};
  EXPECT_EQ(bench::medianWithInterval(half, 0.99).median, kInf);
}

TEST(CostCurves, CurvesStepAtEveryImprovement) {
  const std::vector<bench::SolutionHistory> runs = {{{0.1, 5}, {0.5, 3}}, {{0.2, 4}}, {}};
  const auto curve = bench::costCurve(runs, 1.0, 0.99);
  ASSERT_EQ(curve.size(), 4u);
  const double times[] = {0.1, 0.2, 0.5, 1.0};
  const double solved[] = {1.0 / 3, 2.0 / 3, 2.0 / 3, 2.0 / 3};
  const double medians[] = {kInf, 5, 4, 4};
  for (std::size_t i = 0; i < curve.size(); ++i) {
    EXPECT_EQ(curve[i].time, times[i]);
    EXPECT_DOUBLE_EQ(curve[i].solved, solved[i]);
    EXPECT_EQ(curve[i].cost.median, medians[i]) << i;
  }
  // A solution after the limit is not counted.
  EXPECT_EQ(bench::costCurve({{{2.0, 1}}}, 1.0, 0.99).back().solved, 0);
}

TEST(BenchRecord, ReadsARunLineAndNamesWhatIsWrong) {
  const bench::BenchRun r = bench::benchRunFromJson(
      R"({"scene":"dw-r4","planner":"fdit","label":"fdit-ref","seed":3,"instance":0,)"
      R"("solved":true,"t_init":0.01,"c_init":2.5,"c_final":1.5,"time_limit":0.3,)"
      R"("solutions":[[0.01,2.5],[0.2,1.5]]})");
  EXPECT_EQ(r.problem, "dw-r4");
  EXPECT_EQ(r.planner, "fdit-ref");  // the label, when there is one
  EXPECT_EQ(r.seed, 3u);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.c_final, 1.5);
  EXPECT_EQ(r.time_limit, 0.3);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_EQ(r.solutions[1], std::make_pair(0.2, 1.5));

  auto message = [](const std::string& line) {
    try {
      bench::benchRunFromJson(line);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  EXPECT_NE(message("[1, 2]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(message(R"({"scene":"a","planner":"p","seed":1})").find("no field 'solved'"),
            std::string::npos);
  EXPECT_NE(message(R"({"scene":"a","planner":"p","seed":1,"solved":true,"t_init":"x",)"
                    R"("c_init":null,"c_final":null})")
                .find("'t_init' is not a number"),
            std::string::npos);

  const auto path = std::filesystem::temp_directory_path() / "fdit-bench-record.jsonl";
  std::ofstream(path) << R"({"scene":"a","planner":"p","seed":1,"solved":false,)"
                      << R"("t_init":null,"c_init":null,"c_final":null})"
                      << "\n\n{oops\n";
  try {
    bench::readBenchRuns(path.string());
    FAIL() << "read a damaged file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().file, path.string());
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace fdit
