#pragma once

// One benchmark run as a JSON line: what `fdit plan --json` prints, plus what `fdit bench` adds
// (label, campaign and place in it, status, parameter overrides, provenance, the cost sampled
// over time; bench/README.md lists every field). A runs file holds one such line per run. Read
// back by `fdit bench --from` and `merge`, so tables, plots and logs can be made without planning.

#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"
#include "fdit/bench/campaign.h"

namespace fdit::bench {

// std::invalid_argument saying which field is missing or of the wrong type. `label` (or, when
// absent, `planner`) names the planner; `problem` (or `scene`) the problem.
BenchRun benchRunFromJson(const std::string& line);

// Every run of a file of such lines (blank lines skipped); InputError with file and line.
std::vector<BenchRun> readBenchRuns(const std::string& path);

// How one run's process ended, as the campaign runner saw it.
struct RunOutcome {
  std::string status = run_status::kOk;
  std::string exit;    // Result::describe()
  double seconds = 0;  // start to end
  std::string date;    // start, UTC, ISO 8601
  std::string error;   // the last lines it printed, when it failed
};

// The runs file's line for `run` of `campaign`: the line `fdit plan --json` printed (empty when
// it printed none) with the campaign's fields added. Numbers stay numbers; a failed run has
// the result fields, null or empty. std::invalid_argument when `plan_json` is not a JSON object.
std::string campaignRow(const Campaign& campaign, const PlannedRun& run, const RunOutcome& outcome,
                        const Provenance& provenance, const std::string& plan_json);

// The best cost at `interval`, 2 `interval`, … up to `until` (+inf before the first solution).
std::vector<double> sampleCosts(const std::vector<std::pair<double, double>>& solutions,
                                double interval, double until);

}  // namespace fdit::bench
