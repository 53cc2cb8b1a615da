// The statistics of the benchmark plots: a run's cost at a time, the median's order-statistic
// interval, the curves over several runs, and benchmark run lines read back.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "fdit/bench/bench_record.h"
#include "fdit/bench/cost_curves.h"
#include "fdit/common/input_error.h"
#include "support/plan_results.h"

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

TEST(BenchRecord, ReadsAPlanResultLineAloneAndNamesWhatIsWrong) {
  const std::string line = plan_protocol::encodeResultLine(test::solvedResult());
  const bench::BenchRun r = bench::benchRunFromJson(line);
  EXPECT_EQ(r.problem, "dw-r4");  // the scene names the problem, the planner the row
  EXPECT_EQ(r.planner, "fdit");
  EXPECT_EQ(r.seed, 3u);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(r.c_final, 1.5);
  EXPECT_EQ(r.time_limit, 0.3);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_EQ(r.solutions[1], std::make_pair(0.2, 1.5));
  EXPECT_EQ(r.progress, (std::vector<std::pair<std::string, double>>{
                            {"batches", 4}, {"best cost", 1.5}, {"iterations", 9}}));

  auto message = [](const std::string& text) {
    try {
      bench::benchRunFromJson(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  auto edited = [&](const char* field, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(line);
    j[field] = value;
    return j.dump();
  };
  auto without = [&](const char* field) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase(field);
    return j.dump();
  };
  EXPECT_NE(message("[1, 2]").find("not a JSON object"), std::string::npos);
  // Strict: nothing missing, nothing unknown, nothing of the wrong type, never a default.
  EXPECT_NE(message(without("solved")).find("no field 'solved'"), std::string::npos);
  EXPECT_NE(message(edited("sovled", true)).find("unknown field 'sovled'"), std::string::npos);
  EXPECT_NE(message(edited("t_init", "x")).find("'t_init' is not a number"), std::string::npos);

  const auto path = std::filesystem::temp_directory_path() / "fdit-bench-record.jsonl";
  std::ofstream(path) << line << "\n\n{oops\n";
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
