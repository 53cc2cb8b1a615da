#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fdit::bench {

// A planner as a benchmark names it: "label=planner:param=value,param=value", where the label
// and the parameters are optional ("fdit", "fdit-ref=fdit:variant=reference").
struct PlannerSpec {
  std::string label;
  std::string planner;
  std::vector<std::pair<std::string, std::string>> parameters;
};
// Throws UsageError naming the spec when it cannot be read.
PlannerSpec parsePlannerSpec(const std::string& spec);

// One planning run's outcome as `fdit plan --json` reports it.
struct BenchRun {
  std::string problem;  // scene name
  std::string planner;  // spec label
  int instance = 0;
  unsigned seed = 0;
  bool solved = false;
  std::optional<double> t_init, c_init, c_final;
  double time_limit = 0;
  std::vector<std::pair<double, double>> solutions;  // (seconds, cost) improvements, if recorded
};

struct BenchRow {
  std::string problem, planner;
  int runs = 0, solved = 0;
  std::optional<double> t_init, c_init, c_final;  // medians over the solved runs
};

double median(std::vector<double> values);
// One row per (problem, planner), in first-seen order.
std::vector<BenchRow> summarise(const std::vector<BenchRun>& runs);
// A Markdown table of the rows; for every problem with both `baseline` and `candidate` rows a
// last column gives the candidate's median initial-cost improvement over the baseline in %.
std::string benchTable(const std::vector<BenchRow>& rows, const std::string& baseline = "eit",
                       const std::string& candidate = "fdit");

}  // namespace fdit::bench
