// Table I as a report: medians with intervals (unsolved runs as inf), comparisons on common
// seeds, and the Markdown with the runs' provenance.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fdit/bench/table_report.h"

namespace fdit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bench::BenchRun run(const std::string& problem, const std::string& label, unsigned seed,
                    std::optional<double> c_init) {
  bench::BenchRun r;
  r.problem = problem;
  r.planner = label;
  r.planner_name = label == "eit" ? "eit" : "fdit";
  if (label == "noforce") r.overrides = {{"force", "0"}};
  r.seed = seed;
  r.run = static_cast<int>(seed);
  r.time_limit = 0.3;
  r.solved = c_init.has_value();
  if (c_init) {
    r.t_init = *c_init / 10;
    r.c_init = *c_init;
    r.c_final = *c_init / 2;
  }
  r.campaign = "t";
  r.campaign_id = "0123";
  r.provenance = {"0.1.0", "abc", "1.5.2", "box", "cpu"};
  r.date = "2026-12-17T07:00:00Z";
  r.seconds = 0.5;
  return r;
}

TEST(TableReport, UnsolvedRunsCountAsInfinityInTheMedians) {
  // Five runs, two unsolved: the median is the third of 2, 4, 6, inf, inf.
  std::vector<bench::BenchRun> runs;
  runs.push_back(run("p", "eit", 1, 6));
  runs.push_back(run("p", "eit", 2, std::nullopt));
  runs.push_back(run("p", "eit", 3, 2));
  runs.push_back(run("p", "eit", 4, std::nullopt));
  runs.push_back(run("p", "eit", 5, 4));
  const auto rows = bench::reportRows(runs, {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].solved, 3);
  EXPECT_EQ(rows[0].runs, 5);
  EXPECT_DOUBLE_EQ(rows[0].c_init.median, 6);
  EXPECT_DOUBLE_EQ(rows[0].c_final.median, 3);
  EXPECT_DOUBLE_EQ(rows[0].t_init.median, 0.6);
  EXPECT_FALSE(rows[0].interval);  // 5 runs are too few for 99 %
  // Three unsolved of five: inf.
  runs[4].solved = false;
  EXPECT_EQ(bench::reportRows(runs, {})[0].c_init.median, kInf);
}

TEST(TableReport, TwentyRunsGiveTheOrderStatisticInterval) {
  // n = 20 at 99 %: ranks 4 and 17 (1-based), test_cost_curves works them out.
  std::vector<bench::BenchRun> runs;
  for (unsigned s = 1; s <= 20; ++s) runs.push_back(run("p", "eit", s, s));
  const auto rows = bench::reportRows(runs, {});
  EXPECT_TRUE(rows[0].interval);
  EXPECT_DOUBLE_EQ(rows[0].c_init.median, 10.5);
  EXPECT_DOUBLE_EQ(rows[0].c_init.lower, 4);
  EXPECT_DOUBLE_EQ(rows[0].c_init.upper, 17);
}

TEST(TableReport, ARowIsComparedOnTheSeedsItSharesWithTheBaseline) {
  // The baseline has seeds 1..4 with c_init 10, 10, 40, 40; the ablation seeds 1 and 2 with
  // 8 and 9. On seeds 1-2 the baseline's median is 10, the row's 8.5: +15 %.
  std::vector<bench::BenchRun> runs;
  for (unsigned s = 1; s <= 4; ++s) runs.push_back(run("p", "eit", s, s <= 2 ? 10 : 40));
  runs.push_back(run("p", "noforce", 1, 8));
  runs.push_back(run("p", "noforce", 2, 9));
  runs.push_back(run("q", "eit", 1, 1));  // another problem: never mixed in
  bench::ReportOptions options;
  options.baselines = {"eit", "missing"};
  const auto rows = bench::reportRows(runs, options);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].label, "eit");
  EXPECT_TRUE(rows[0].against.empty());  // not against itself; "missing" has no row
  const bench::ReportRow& r = rows[1];
  EXPECT_EQ(r.spec, "fdit:force=0");
  ASSERT_EQ(r.against.size(), 1u);
  const bench::Comparison& c = r.against[0];
  EXPECT_EQ(c.pairs, 2u);
  EXPECT_DOUBLE_EQ(c.base_median, 10);
  EXPECT_DOUBLE_EQ(c.row_median, 8.5);
  ASSERT_TRUE(c.gain);
  EXPECT_DOUBLE_EQ(*c.gain, 15);
  EXPECT_DOUBLE_EQ(c.test.u, 0);  // both of the row's below both of the baseline's
  EXPECT_EQ(rows[2].problem, "q");
}

TEST(TableReport, AnInfiniteMedianHasNoGainButStillATest) {
  std::vector<bench::BenchRun> runs;
  for (unsigned s = 1; s <= 3; ++s) {
    runs.push_back(run("p", "eit", s, 5));
    runs.push_back(run("p", "fdit", s, std::nullopt));
  }
  bench::ReportOptions options;
  options.baselines = {"eit"};
  const auto rows = bench::reportRows(runs, options);
  ASSERT_EQ(rows[1].against.size(), 1u);
  EXPECT_FALSE(rows[1].against[0].gain);
  EXPECT_DOUBLE_EQ(rows[1].against[0].test.u, 9);  // every inf above every 5
}

TEST(TableReport, TheMarkdownHasProvenanceOverviewAndAProblemTable) {
  std::vector<bench::BenchRun> runs;
  for (unsigned s = 1; s <= 2; ++s) {
    runs.push_back(run("dw", "eit", s, 4));
    runs.push_back(run("dw", "noforce", s, s == 1 ? std::optional<double>(2) : std::nullopt));
  }
  runs.back().status = "timeout";
  runs.back().date =
      "2026-12-17T08:01:30Z";  // ends 0.5 s later, 1:01:30.5 after the first (rounded: 1:01:31)
  bench::ReportOptions options;
  options.title = "Table I";
  options.baselines = {"eit"};
  const std::string md = bench::reportMarkdown(runs, options);
  EXPECT_NE(md.find("# Table I\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- Runs: 4 of campaign t (id 0123)"), std::string::npos) << md;
  EXPECT_NE(md.find("at commit abc, OMPL 1.5.2"), std::string::npos) << md;
  EXPECT_NE(md.find("- Machine: box, cpu"), std::string::npos) << md;
  EXPECT_NE(md.find("started 2026-12-17T07:00:00Z, last ended 2026-12-17T08:01:31Z: 1:01:31"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("did not end with a result (unsolved here): 1 timeout"), std::string::npos)
      << md;
  EXPECT_NE(md.find("## c_init against eit: change of the median in % (p)\n\n| row | dw |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## dw (time limit 0.3 s)"), std::string::npos) << md;
  // Medians of {4, 4} and {2, inf}; 2 runs: no interval; {2, inf} against {4, 4}: U = 2, p 1.
  EXPECT_NE(md.find("| eit | `eit` | 2/2 | 0.4 | 4 | 2 |  |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| noforce | `fdit:force=0` | 1/2 (1 not ok) | inf | inf | inf | - (p 1) |\n"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace fdit
