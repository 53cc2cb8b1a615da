#pragma once

#include <cstddef>
#include <cstdint>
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

// Where and with what a run was made.
struct Provenance {
  std::string fdit_version, fdit_commit, ompl_version;
  std::string host, cpu;  // host name, CPU model
};

// How a run's process ended, as a runs file records it.
namespace run_status {
inline constexpr const char* kOk = "ok";            // it printed its result
inline constexpr const char* kFailed = "failed";    // a non-zero exit code, or no result
inline constexpr const char* kCrashed = "crashed";  // a signal of its own (SIGSEGV, SIGABRT, …)
inline constexpr const char* kKilled = "killed";    // a signal from outside (SIGKILL, SIGTERM)
inline constexpr const char* kTimeout = "timeout";  // still running at its limit plus the margin
}  // namespace run_status

// One planning run's outcome as `fdit plan --json` reports it, with what a campaign adds.
struct BenchRun {
  std::string problem;  // the campaign's problem name (the scene's, unless it renamed it)
  std::string planner;  // spec label
  int instance = 0;
  unsigned seed = 0;
  bool solved = false;
  std::optional<double> t_init, c_init, c_final;
  double time_limit = 0;
  std::vector<std::pair<double, double>> solutions;  // (seconds, cost) improvements, if recorded

  // Written by campaigns; a line `fdit plan --json` printed alone has none of it (status ok).
  std::string status = run_status::kOk;
  std::string exit;          // how the process ended ("exit code 0", "killed by SIGKILL", …)
  std::string planner_name;  // the planner the label stands for
  std::string campaign, campaign_id;
  std::optional<std::size_t> index;  // in the campaign's run list
  std::size_t campaign_runs = 0;     // the list's length
  int run = 0;                       // 1-based run number
  unsigned batches = 0;
  double seconds = 0;    // its process, start to end
  double wall_time = 0;  // its solve call
  std::uint64_t states = 0, state_checks = 0, motion_checks = 0;
  std::vector<std::pair<std::string, std::string>> overrides;   // the spec's, in order
  std::vector<std::pair<std::string, std::string>> parameters;  // every value it ran with
  std::vector<std::pair<std::string, double>> progress;  // the planner's counters, at the end
  double cost_interval = 0;   // the best cost at cost_interval, 2 cost_interval, …:
  std::vector<double> costs;  // +inf before the first solution
  Provenance provenance;
  std::string date;  // its start, UTC, ISO 8601
  std::string line;  // the JSON line it was read from
};

struct BenchRow {
  std::string problem, planner;
  int runs = 0, solved = 0;
  // Medians over every run, an unsolved one counting as +inf (so inf when half or more are).
  std::optional<double> t_init, c_init, c_final;
};

double median(std::vector<double> values);
// One row per (problem, planner), in first-seen order.
std::vector<BenchRow> summarise(const std::vector<BenchRun>& runs);
// A Markdown table of the rows; for every problem with both `baseline` and `candidate` rows a
// last column gives the candidate's median initial-cost improvement over the baseline in %.
std::string benchTable(const std::vector<BenchRow>& rows, const std::string& baseline = "eit",
                       const std::string& candidate = "fdit");

}  // namespace fdit::bench
