#pragma once

// One benchmark run as a JSON line: what `fdit plan --json` prints (plan_protocol), plus what
// `fdit bench` adds (label, campaign and place in it, status, parameter overrides, provenance,
// the cost sampled over time; bench/README.md lists every field). A runs file holds one such
// line per run. Read back by `fdit bench --from` and `merge`, so tables, plots and logs can be
// made without planning.

#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"
#include "fdit/bench/campaign.h"
#include "fdit/plan_protocol/plan_result.h"

namespace fdit::bench {

// One line of a runs file: a campaign's row (campaignRow), or a line `fdit plan --json` printed
// on its own (its scene names the problem, its planner the row). Strict: std::invalid_argument
// naming a missing field, an unknown one or one of the wrong type.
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

// The runs file's line for `run` of `campaign`: the campaign's fields, then the result the run
// printed (`result`, null exactly when the status is not ok: then the result fields are null
// or empty and `error` holds its last lines), its cost over time and the provenance.
std::string campaignRow(const Campaign& campaign, const PlannedRun& run, const RunOutcome& outcome,
                        const Provenance& provenance, const plan_protocol::PlanResult* result);

// The best cost at `interval`, 2 `interval`, … up to `until` (+inf before the first solution).
std::vector<double> sampleCosts(const std::vector<std::pair<double, double>>& solutions,
                                double interval, double until);

}  // namespace fdit::bench
