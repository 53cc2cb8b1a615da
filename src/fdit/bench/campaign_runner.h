#pragma once

// Runs a campaign's runs, each its own `fdit plan --json` process (OMPL seeds its generators
// once a process, so that is what makes a run's seed mean what it means on the command line),
// at most J at once, and survives them: a run that crashes, is killed or outlives its time
// limit plus the campaign's margin (then SIGTERM, and SIGKILL a second later) is recorded with
// that status and the campaign goes on. Every run that ends is appended to the runs file and
// flushed to the disk before the next is recorded, so after an interrupt or a power cut
// `--resume` skips the runs already there and loses none. On a terminal a progress bar with an
// ETA; otherwise a plain line now and then.

#include <cstddef>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdit/bench/benchmark.h"
#include "fdit/bench/campaign.h"
#include "fdit/plan_protocol/plan_request.h"

namespace fdit::bench {

enum class ProgressStyle { kAuto, kBar, kLines };

struct RunnerOptions {
  std::string fdit;   // the program whose `plan` makes the runs (the caller's own)
  unsigned jobs = 2;  // runs at once
  std::string out;    // the runs file; empty: keep the runs in memory only
  bool resume = false;
  Shard shard;
  Provenance provenance;
  std::ostream* log = nullptr;                    // progress and messages; nullptr: std::cerr
  ProgressStyle progress = ProgressStyle::kAuto;  // kAuto: a bar when `log` is a terminal
  double line_period = 10;                        // seconds between plain progress lines
};

struct CampaignOutcome {
  // This campaign's runs in the runs file, from earlier sessions too, in run-list order.
  std::vector<BenchRun> runs;
  std::size_t planned = 0;  // runs of this shard
  std::size_t skipped = 0;  // of those, already in the runs file
  std::size_t ran = 0;      // made now
  std::size_t failed = 0;   // of those, not "ok"
  double seconds = 0;       // wall time of this session
};

// Thrown once every run that had ended when SIGINT or SIGTERM came is recorded; the runs still
// going were ended and are not recorded. Its message says how to resume.
class CampaignInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// UsageError when the runs file exists and holds runs but `resume` is not set, and InputError
// when it holds runs of another campaign.
CampaignOutcome runCampaign(const Campaign& campaign, const RunnerOptions& options);

// The status (run_status) a run's row records, from how its process ended and whether it
// printed a result line: exit code 2 is fdit's refusal of its input and so "failed", whatever
// else happened; a time-out, a signal of its own ("crashed") or from outside ("killed"), any
// other exit code or no result line ("failed").
// `signal` 0 when it exited by itself.
const char* runStatus(int exit_code, int signal, bool timed_out, bool has_result_line);

// What one run asks `fdit plan` for (plan_protocol::planCommand makes its command line).
plan_protocol::PlanRequest planRequest(const Campaign& campaign, const PlannedRun& run);

// One progress line: "[#####-----]  50 %  10/20 runs  1 failed  0:12 gone  ETA 0:12"; the bar
// when `bar_width` > 0.
std::string progressText(std::size_t done, std::size_t total, std::size_t failed, double elapsed,
                         double eta, int bar_width);

}  // namespace fdit::bench
