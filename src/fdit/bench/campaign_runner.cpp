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
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "fdit/bench/bench_record.h"
#include "fdit/bench/machine.h"
#include "fdit/bench/runs_file.h"
#include "fdit/common/input_error.h"
#include "fdit/common/json_parse.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/plan_protocol/plan_result.h"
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

std::string specText(const std::string& planner,
                     const std::vector<std::pair<std::string, std::string>>& parameters) {
  std::string s = planner;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    s += (i ? "," : ":") + parameters[i].first + "=" + parameters[i].second;
  }
  return s;
}

// What makes the campaign of the runs file's `runs` another one than `c`, as far as its lines
// tell: the first run whose name, batch limit, problem, time limit or planner spec is not this
// campaign's; else the run counts, what this campaign lists beyond the file's, or a scene
// file's content, which the lines do not hold.
std::string whatDiffers(const Campaign& c, const std::vector<BenchRun>& runs) {
  for (const BenchRun& run : runs) {
    if (run.campaign_id.empty()) return "a line there is one fdit plan printed, of no campaign";
    if (run.campaign != c.name) return "it is campaign " + run.campaign + ", this is " + c.name;
    if (run.batches != c.batches) {
      return "its runs stop after " + std::to_string(run.batches) + " batches, this campaign's " +
             (c.batches ? "after " + std::to_string(c.batches) : "at their time limit");
    }
    const auto problem = std::find_if(c.problems.begin(), c.problems.end(),
                                      [&](const Problem& p) { return p.name == run.problem; });
    if (problem == c.problems.end()) return "its problem " + run.problem + " is not in this one";
    if (problem->time_limit != run.time_limit) {
      return run.problem + "'s time limit is " + formatReal(run.time_limit) + " s there, " +
             formatReal(problem->time_limit) + " s here";
    }
    const auto spec =
        std::find_if(c.planners.begin(), c.planners.end(),
                     [&](const PlannerEntry& e) { return e.spec.label == run.planner; });
    if (spec == c.planners.end()) return "its planner spec " + run.planner + " is not in this one";
    const std::string there = specText(run.planner_name, run.overrides);
    const std::string here = specText(spec->spec.planner, spec->spec.parameters);
    if (there != here) return "spec " + run.planner + " is " + there + " there, " + here + " here";
  }
  return "the run counts, the problems or planners this one lists beyond it, or a scene file's "
         "content differ";
}

// `--resume` with more runs per problem and planner than the runs file's campaign, which is this
// campaign otherwise (its id with the file's count is the file's id): the file's runs keep their
// results, are stamped with this campaign's id, length and their place in its longer run list
// (the file rewritten whole, atomically), and the rest are made; a line says what changed. A file
// of this very campaign, or of another one, is left to the caller's check.
void extendGrownCampaign(const Campaign& c, const std::string& out, RunsFileContents& existing,
                         std::ostream& log) {
  if (existing.runs.empty()) return;
  const std::string old_id = existing.runs.front().campaign_id;
  const std::string id = c.id();
  if (old_id == id) return;
  for (const BenchRun& r : existing.runs) {
    if (r.campaign_id != old_id || !r.index) return;
  }
  const int now = uniformRuns(c);
  const std::size_t cells = c.problems.size() * c.planners.size();
  const std::size_t had_total = existing.runs.front().campaign_runs;
  if (now == 0 || cells == 0 || had_total % cells != 0) return;
  const int had = static_cast<int>(had_total / cells);
  if (withRuns(c, had).id() != old_id) return;
  if (had > now) {
    throw UsageError(out + " holds campaign " + c.name + " with " + std::to_string(had) +
                     " runs per problem and planner; --runs " + std::to_string(now) +
                     " asks for fewer, which is another campaign: give another --out (or read "
                     "those runs with --from)");
  }
  const std::vector<PlannedRun> list = runList(c);
  std::map<std::tuple<std::string, std::string, int>, std::size_t> place;
  for (const PlannedRun& r : list) {
    place[{c.problems[r.problem].name, c.planners[r.planner].spec.label, r.run}] = r.index;
  }
  OutputFile file(out);
  for (std::size_t i = 0; i < existing.runs.size(); ++i) {
    BenchRun& r = existing.runs[i];
    const auto at = place.find({r.problem, r.planner, r.run});
    if (at == place.end()) return;  // not a run of this campaign after all: the caller says so
    nlohmann::ordered_json j = parseOrderedJsonText(r.line);
    j["campaign_id"] = id;
    j["campaign_runs"] = list.size();
    j["index"] = at->second;
    r = benchRunFromJson(j.dump());
    file.stream() << r.line << "\n";
    existing.lines[i] = static_cast<int>(i) + 1;
  }
  file.commit();
  log << "fdit bench: " << out << " holds " << existing.runs.size() << " runs of campaign "
      << c.name << " (" << had << " per problem and planner, id " << old_id << "); --runs " << now
      << " extends it to " << list.size() << " runs (id " << id
      << "): they keep their results, stamped with the new id and their place in the list\n";
}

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

plan_protocol::PlanRequest planRequest(const Campaign& c, const PlannedRun& r) {
  const Problem& problem = c.problems.at(r.problem);
  const PlannerSpec& spec = c.planners.at(r.planner).spec;
  plan_protocol::PlanRequest request;
  request.json = true;
  request.scene = problem.scene_file;
  request.instance = r.instance;
  request.planner = spec.planner;
  request.seed = r.seed;
  request.time = problem.time_limit;
  request.batches = c.batches;
  request.settings = spec.parameters;
  return request;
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
    if (o.resume) extendGrownCampaign(c, o.out, existing, log);
    for (std::size_t i = 0; i < existing.runs.size(); ++i) {
      BenchRun& r = existing.runs[i];
      if (r.campaign_id != id || !r.index) {
        throw InputError({o.out, existing.lines[i], 0},
                         "a run of campaign " + (r.campaign.empty() ? "(none)" : r.campaign) +
                             " (id " + r.campaign_id + "), not of " + c.name + " (id " + id +
                             ") from " + c.source + ": " + whatDiffers(c, existing.runs) +
                             "; --resume continues the same campaign only, or one with more "
                             "--runs");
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
    command.argv = plan_protocol::planCommand(o.fdit, planRequest(c, r));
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
    std::optional<plan_protocol::PlanResult> printed;
    if (end.status == run_status::kOk) {
      try {
        printed = plan_protocol::decodeResultLine(line);
      } catch (const plan_protocol::ResultLineError& e) {  // a result line that is not one
        end.status = run_status::kFailed;
        end.exit += ", and its result line did not read (" + std::string(e.what()) + ")";
      }
    }
    if (end.status != run_status::kOk) end.error = tail(result.output, 12);
    const std::string row = campaignRow(c, r, end, o.provenance, printed ? &*printed : nullptr);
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
