#include "fdit/bench/campaign_runner.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "fdit/bench/bench_record.h"
#include "fdit/bench/machine.h"
#include "fdit/bench/runs_file.h"
#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"
#include "fdit/process/child_process.h"
#include "fdit/process/shell_quote.h"

namespace fdit::bench {
namespace {

using Clock = std::chrono::steady_clock;

volatile sig_atomic_t g_interrupt = 0;

void onInterrupt(int signal) {
  g_interrupt = signal;
}

// SIGINT and SIGTERM set a flag while it lives (no SA_RESTART, so a wait wakes up), and their
// old handlers come back after.
class InterruptFlag {
 public:
  InterruptFlag() {
    g_interrupt = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptFlag() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;
  int signal() const { return g_interrupt; }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

// The last `n` lines of a process's output, for the record of a failed run.
std::string tail(const std::string& text, int n) {
  std::size_t at = text.size();
  while (at > 0 && text[at - 1] == '\n') --at;
  const std::size_t end = at;
  for (int lines = 0; at > 0 && lines < n; --at) {
    if (text[at - 1] == '\n' && ++lines == n) break;
  }
  return text.substr(at, end - at);
}

// The JSON line a run printed last (OMPL may warn before it), or "" when there is none.
std::string resultLine(const std::string& output) {
  std::string out = output;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  const auto start = out.rfind('\n') + 1;  // npos + 1 == 0: a single line
  if (out.compare(start, 1, "{") != 0) return "";
  return out.substr(start);
}

bool fromOutside(int signal) {
  return signal == SIGKILL || signal == SIGTERM || signal == SIGINT || signal == SIGHUP ||
         signal == SIGQUIT;
}

// The work a run stands for, for the ETA: its time limit and what starting it costs.
double work(const Campaign& c, const PlannedRun& r) {
  return c.problems[r.problem].time_limit + 0.15;
}

class Progress {
 public:
  Progress(std::ostream& log, ProgressStyle style, double period, std::size_t total,
           double total_work, unsigned jobs)
      : log_(log), period_(period), total_(total), work_left_(total_work), jobs_(jobs) {
    bar_ = style == ProgressStyle::kBar ||
           (style == ProgressStyle::kAuto && &log == &std::cerr && isatty(STDERR_FILENO));
    start_ = last_line_ = estimated_ = Clock::now();
    // Before any run ended, the work shared among the jobs.
    eta_ = std::max(0.0, work_left_) / std::max(1u, jobs_);
  }

  void ended(double work, bool failed) {
    ++done_;
    failed_ += failed ? 1 : 0;
    work_done_ += work;
    work_left_ -= work;
    // The work left at the seconds per unit of work so far; until the next run ends, this
    // estimate counts down with the clock.
    estimated_ = Clock::now();
    eta_ = std::max(0.0, work_left_) * std::chrono::duration<double>(estimated_ - start_).count() /
           work_done_;
    show(false);
  }
  // A message of its own line (the bar is drawn again under it).
  void say(const std::string& message) {
    if (bar_) log_ << "\r\033[K";
    log_ << message << "\n";
    if (bar_) show(false);
    log_.flush();
  }
  // The clock moved: a bar shows it, plain lines come when their period has passed.
  void tick() { show(false); }
  void finish() {
    show(true);
    if (bar_) log_ << "\n";
    log_.flush();
  }

 private:
  void show(bool last) {
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta =
        std::max(0.0, eta_ - std::chrono::duration<double>(now - estimated_).count());
    if (bar_) {
      log_ << "\r\033[K"
           << "fdit bench " << progressText(done_, total_, failed_, elapsed, eta, 30) << std::flush;
      return;
    }
    if (!last && std::chrono::duration<double>(now - last_line_).count() < period_) return;
    if (last && lines_ > 0 && line_done_ == done_) return;  // said already
    last_line_ = now;
    line_done_ = done_;
    ++lines_;
    log_ << "fdit bench: " << progressText(done_, total_, failed_, elapsed, eta, 0) << "\n"
         << std::flush;
  }

  std::ostream& log_;
  double period_;
  std::size_t total_, done_ = 0, failed_ = 0;
  std::size_t lines_ = 0, line_done_ = 0;  // plain lines so far; runs done at the last one
  double work_left_, work_done_ = 0;
  unsigned jobs_;
  bool bar_ = false;
  double eta_ = 0;  // seconds left as estimated at `estimated_`
  Clock::time_point start_, last_line_, estimated_;
};

}  // namespace

std::string progressText(std::size_t done, std::size_t total, std::size_t failed, double elapsed,
                         double eta, int bar_width) {
  const double share = total ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  std::string s;
  if (bar_width > 0) {
    const int full = static_cast<int>(std::floor(share * bar_width));
    s = "[" + std::string(static_cast<std::size_t>(full), '#') +
        std::string(static_cast<std::size_t>(bar_width - full), '-') + "] ";
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%3d %%  %zu/%zu runs", static_cast<int>(std::floor(share * 100)),
                done, total);
  s += buf;
  if (failed) s += "  " + std::to_string(failed) + " failed";
  s += "  " + clock(elapsed) + " gone";
  s += done < total ? "  ETA " + clock(eta) : "  done";
  return s;
}

const char* runStatus(int exit_code, int signal, bool timed_out, bool has_result_line) {
  if (signal == 0 && exit_code == 2) return run_status::kFailed;
  if (timed_out) return run_status::kTimeout;
  if (signal != 0) return fromOutside(signal) ? run_status::kKilled : run_status::kCrashed;
  if (exit_code != 0 || !has_result_line) return run_status::kFailed;
  return run_status::kOk;
}

std::vector<std::string> planCommand(const std::string& fdit, const Campaign& c,
                                     const PlannedRun& r) {
  const Problem& problem = c.problems.at(r.problem);
  const PlannerSpec& spec = c.planners.at(r.planner).spec;
  std::vector<std::string> argv = {
      fdit, "plan", "--json", "--scene", problem.scene_file, "--planner", spec.planner};
  argv.insert(argv.end(), {"--seed", std::to_string(r.seed), "--time", exact(problem.time_limit)});
  if (r.instance) argv.insert(argv.end(), {"--instance", std::to_string(r.instance)});
  if (c.batches) argv.insert(argv.end(), {"--batches", std::to_string(c.batches)});
  for (const auto& [k, v] : spec.parameters) argv.insert(argv.end(), {"--set", k + "=" + v});
  return argv;
}

CampaignOutcome runCampaign(const Campaign& c, const RunnerOptions& o) {
  std::ostream& log = o.log ? *o.log : std::cerr;
  const auto t0 = Clock::now();
  const std::string id = c.id();
  CampaignOutcome outcome;

  // What the runs file holds already.
  std::vector<BenchRun> kept;
  std::set<std::size_t> done;
  if (!o.out.empty()) {
    RunsFileContents existing = readRunsFile(o.out, o.resume);
    if (!existing.runs.empty() && !o.resume) {
      throw UsageError(o.out + " already holds runs; --resume continues its campaign, or " +
                       "remove it (or choose another --out) to start again");
    }
    if (existing.dropped_bytes > 0) {
      log << "fdit bench: " << o.out << ": its last line was cut short (" << existing.dropped_bytes
          << " bytes); dropped it, that run is made again\n";
    }
    for (std::size_t i = 0; i < existing.runs.size(); ++i) {
      BenchRun& r = existing.runs[i];
      if (r.campaign_id != id || !r.index) {
        throw InputError({o.out, existing.lines[i], 0},
                         "a run of campaign " + (r.campaign.empty() ? "(none)" : r.campaign) +
                             " (id " + r.campaign_id + "), not of " + c.name + " (id " + id +
                             ") from " + c.source + "; --resume continues the same campaign only");
      }
      if (done.insert(*r.index).second) kept.push_back(std::move(r));
    }
  }

  const std::vector<PlannedRun> all = runList(c);
  std::vector<PlannedRun> todo;
  for (const PlannedRun& r : all) {
    if (!o.shard.contains(r.index)) continue;
    ++outcome.planned;
    if (done.count(r.index)) {
      ++outcome.skipped;
    } else {
      todo.push_back(r);
    }
  }

  std::vector<process::Job> jobs;
  double total_work = 0;
  for (const PlannedRun& r : todo) {
    process::Command command;
    command.argv = planCommand(o.fdit, c, r);
    command.timeout = c.problems[r.problem].time_limit + c.timeout_margin;
    command.grace = 1;
    jobs.push_back({command, {}});
    total_work += work(c, r);
  }
  std::unique_ptr<RunsAppender> out;
  if (!o.out.empty()) out = std::make_unique<RunsAppender>(o.out);

  {
    std::string what = std::to_string(todo.size()) + " runs of campaign " + c.name;
    if (o.shard.count > 1) what += ", shard " + o.shard.str();
    if (outcome.skipped) what += " (" + std::to_string(outcome.skipped) + " already done)";
    log << "fdit bench: " << what << ", " << std::max(1u, o.jobs) << " at once"
        << (o.out.empty() ? "" : " -> " + o.out) << "\n"
        << std::flush;
  }
  Progress progress(log, o.progress, o.line_period, todo.size(), total_work, o.jobs);
  InterruptFlag interrupt;
  std::vector<BenchRun> made;
  auto record = [&](std::size_t i, const process::Result& result) {
    const PlannedRun& r = todo[i];
    const bool interrupted_run = interrupt.signal() != 0 && result.signal != 0 && !result.timed_out;
    if (interrupted_run || !result.ran) {
      if (interrupt.signal()) throw CampaignInterrupted("interrupted");
      return;
    }
    RunOutcome end;
    end.exit = result.describe();
    end.seconds = result.seconds;
    end.date = utcDate(std::time(nullptr) - static_cast<std::time_t>(std::lround(result.seconds)));
    std::string line = resultLine(result.output);
    end.status = runStatus(result.exit_code, result.signal, result.timed_out, !line.empty());
    if (end.status == run_status::kFailed && result.exit_code == 0) {
      end.exit = "exit code 0 but no result line";
    }
    if (end.status != run_status::kOk) {
      line.clear();
      end.error = tail(result.output, 12);
    }
    std::string row;
    try {
      row = campaignRow(c, r, end, o.provenance, line);
    } catch (const std::exception& e) {  // a result line that is not one
      end.status = run_status::kFailed;
      end.exit += ", and its result line did not read (" + std::string(e.what()) + ")";
      end.error = tail(result.output, 12);
      row = campaignRow(c, r, end, o.provenance, "");
    }
    if (out) out->append(row);
    made.push_back(benchRunFromJson(row));
    ++outcome.ran;
    const bool failed = end.status != run_status::kOk;
    if (failed) {
      ++outcome.failed;
      progress.say("fdit bench: " + c.problems[r.problem].name + " / " +
                   c.planners[r.planner].spec.label + " run " + std::to_string(r.run) + ": " +
                   end.exit + "; recorded as " + end.status + ", going on");
    }
    progress.ended(work(c, r), failed);
    if (interrupt.signal()) throw CampaignInterrupted("interrupted");
  };
  try {
    // Between runs' ends too, so that the bar's clock and the plain lines keep coming while
    // long runs are going.
    process::runJobs(jobs, std::max(1u, o.jobs), record,
                     {std::min(1.0, o.line_period), [&] { progress.tick(); }});
  } catch (const CampaignInterrupted&) {
    progress.finish();
    const std::size_t have = kept.size() + made.size();
    std::string message = "interrupted (" + process::signalName(interrupt.signal()) + "); " +
                          std::to_string(made.size()) + " runs made now";
    if (!o.out.empty()) {
      message += ", " + std::to_string(have) + " of " + std::to_string(outcome.planned) + " in " +
                 o.out + "; the same command with --resume makes the rest";
    }
    throw CampaignInterrupted(message);
  }
  progress.finish();

  outcome.runs = std::move(kept);
  outcome.runs.insert(outcome.runs.end(), made.begin(), made.end());
  std::stable_sort(outcome.runs.begin(), outcome.runs.end(),
                   [](const BenchRun& a, const BenchRun& b) { return *a.index < *b.index; });
  outcome.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return outcome;
}

}  // namespace fdit::bench
