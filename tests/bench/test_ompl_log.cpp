// OMPL benchmark logs: written from runs, read back by the project's own reader (which checks
// the structure ompl_benchmark_statistics.py relies on), compared run by run.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fdit/bench/bench_record.h"
#include "fdit/bench/ompl_log.h"
#include "fdit/common/input_error.h"

namespace fdit {
namespace {

bench::BenchRun run(const std::string& label, int n, bool solved, const std::string& status) {
  bench::BenchRun r;
  r.problem = "dw-r4";
  r.planner = label;
  r.planner_name = "fdit";
  r.overrides = {{"force", "0"}};
  r.parameters = {{"force", "0"}, {"samples_per_batch", "200"}};
  r.campaign = "c";
  r.campaign_id = "0123456789abcdef";
  r.run = n;
  r.seed = static_cast<unsigned>(n);
  r.instance = n % 3;
  r.time_limit = 0.3;
  r.status = status;
  r.solved = solved;
  if (solved) {
    r.t_init = 0.01 * n;
    r.c_init = 2.0 + n;
    r.c_final = 1.5 + n / 3.0;
    r.solutions = {{*r.t_init, *r.c_init}, {0.2, *r.c_final}};
  }
  r.wall_time = 0.3;
  r.seconds = 0.41;
  r.states = 100u + static_cast<unsigned>(n);
  r.state_checks = 1000;
  r.motion_checks = 50;
  r.progress = {{"batches", 4.0 + n}, {"best cost", 1.5}, {"mean k", 12.5}};
  r.cost_interval = 0.1;
  r.costs = bench::sampleCosts(r.solutions, 0.1, 0.3);
  r.provenance = {"0.1.0", "abc", "1.5.2", "host-" + std::to_string(n % 2), "cpu"};
  r.date = "2024-01-02T03:04:0" + std::to_string(n) + "Z";
  return r;
}

TEST(OmplLog, ReadsBackRunByRun) {
  std::vector<bench::BenchRun> runs = {run("a", 1, true, "ok"), run("b", 1, false, "ok"),
                                       run("a", 2, false, "killed"), run("b", 2, true, "ok")};
  runs.push_back(run("a", 3, true, "ok"));
  runs.back().problem = "other";  // another problem's: not in this log
  const std::string text = bench::omplBenchmarkLog(runs, "dw-r4");
  const bench::OmplLog log = bench::parseOmplLog(text, "dw-r4.log");

  EXPECT_EQ(log.library, "fdit");
  EXPECT_EQ(log.version, "0.1.0");
  EXPECT_EQ(log.experiment, "c-dw-r4");
  EXPECT_EQ(log.host, "host-1,host-0");
  EXPECT_EQ(log.date, "2024-01-02 03:04:01");
  EXPECT_EQ(log.time_limit, 0.3);
  EXPECT_EQ(log.run_count, 2);
  EXPECT_NEAR(log.total_time, 4 * 0.41, 1e-12);
  EXPECT_EQ(log.cpu, "cpu\n");
  const std::map<std::string, std::string> props(log.experiment_properties.begin(),
                                                 log.experiment_properties.end());
  EXPECT_EQ(props.at("ompl_version VARCHAR(32)"), "1.5.2");
  EXPECT_EQ(props.at("campaign_id VARCHAR(16)"), "0123456789abcdef");
  ASSERT_EQ(log.enums.size(), 1u);
  EXPECT_EQ(log.enums[0][0], "status");
  EXPECT_EQ(log.enums[0][7], "Exact solution");  // value 6, after the name
  EXPECT_EQ(log.enums[0][8], "Crash");

  ASSERT_EQ(log.planners.size(), 2u);
  for (const auto& planner : log.planners) {
    const std::string label = planner.name.substr(std::string("geometric_").size());
    EXPECT_EQ(planner.name, "geometric_" + label);
    const std::map<std::string, std::string> common(planner.common.begin(), planner.common.end());
    EXPECT_EQ(common.at("samples_per_batch"), "200");
    EXPECT_EQ(common.at("fdit overrides"), "force=0");
    // Properties sorted as OMPL sorts them, with the planner's counters (whole: INTEGER).
    EXPECT_TRUE(std::is_sorted(planner.properties.begin(), planner.properties.end()));
    auto column = [&](const std::string& name) {
      const auto it = std::find(planner.properties.begin(), planner.properties.end(), name);
      EXPECT_NE(it, planner.properties.end()) << name;
      return static_cast<std::size_t>(it - planner.properties.begin());
    };
    std::vector<const bench::BenchRun*> mine;
    for (const auto& r : runs) {
      if (r.problem == "dw-r4" && r.planner == label) mine.push_back(&r);
    }
    ASSERT_EQ(planner.runs.size(), mine.size());
    ASSERT_EQ(planner.progress.size(), mine.size());
    EXPECT_EQ(planner.progress_properties,
              (std::vector<std::string>{"best cost REAL", "time REAL"}));
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const bench::BenchRun& r = *mine[i];
      const auto& v = planner.runs[i];
      const bool ok = r.status == "ok";
      EXPECT_EQ(v[column("solved BOOLEAN")], r.solved ? "1" : "0");
      EXPECT_EQ(v[column("status ENUM")], !ok ? "7" : r.solved ? "6" : "4");
      EXPECT_EQ(v[column("seed INTEGER")], std::to_string(r.seed));
      EXPECT_EQ(v[column("run INTEGER")], std::to_string(r.run));
      EXPECT_EQ(v[column("instance INTEGER")], std::to_string(r.instance));
      EXPECT_EQ(v[column("batches INTEGER")], std::to_string(4 + r.run));
      EXPECT_EQ(v[column("mean k REAL")], "12.5");
      if (r.solved) {
        EXPECT_EQ(std::stod(v[column("best cost REAL")]), *r.c_final);  // exactly
        EXPECT_EQ(std::stod(v[column("first solution cost REAL")]), *r.c_init);
        EXPECT_EQ(std::stod(v[column("first solution time REAL")]), *r.t_init);
      } else {
        EXPECT_EQ(v[column("best cost REAL")], "");
      }
      EXPECT_EQ(std::stod(v[column("time REAL")]), ok ? r.wall_time : r.seconds);
      // The cost over time, point by point.
      ASSERT_EQ(planner.progress[i].size(), r.costs.size());
      for (std::size_t k = 0; k < r.costs.size(); ++k) {
        const auto& point = planner.progress[i][k];
        EXPECT_NEAR(std::stod(point[1]), 0.1 * static_cast<double>(k + 1), 1e-9);
        if (std::isinf(r.costs[k])) {
          EXPECT_EQ(point[0], "inf");
        } else {
          EXPECT_EQ(std::stod(point[0]), r.costs[k]);
        }
      }
    }
  }
}

TEST(OmplLog, TheReaderNamesTheLineThatBreaksTheFormat) {
  const std::string good =
      bench::omplBenchmarkLog({run("a", 1, true, "ok"), run("a", 2, true, "ok")}, "dw-r4");
  EXPECT_NO_THROW(bench::parseOmplLog(good, "good.log"));
  auto lineOf = [](const std::string& text) {
    try {
      bench::parseOmplLog(text, "bad.log");
    } catch (const InputError& e) {
      return e.where().line;
    }
    return -1;
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_EQ(lineOf(replaced("Running on", "Runing on")), 10);
  EXPECT_GT(lineOf(replaced("2 runs\n", "3 runs\n")), 10);  // one run too few
  EXPECT_GT(lineOf(replaced(" seconds per run", " s per run")), 10);
  EXPECT_NE(lineOf(good.substr(0, good.size() - 2)), -1);  // no closing '.'
  EXPECT_NE(lineOf(good + "extra\n"), -1);
}

}  // namespace
}  // namespace fdit
