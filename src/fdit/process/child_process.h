#pragma once

// Child processes without a shell: a program and its arguments started with posix_spawn, stdin
// from /dev/null, stdout and stderr together into a string or a file, and a wall-clock
// time-out after which the child gets SIGTERM and, if it is still there a grace later, SIGKILL.
// One child (run) or many, at most J at once, each reported as it ends (runJobs).
//
// Children stay in this process's process group, so a Ctrl-C at the terminal stops them too.
// Only the child itself is signalled at its time-out, not processes it started.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fdit::process {

struct Command {
  std::vector<std::string> argv;  // argv[0] names the program: a path, or a name looked up in PATH
  std::string output_file;        // empty: capture stdout and stderr into Result::output
  double timeout = 0;             // seconds of wall clock before SIGTERM; <= 0: none
  double grace = 2;               // seconds after SIGTERM before SIGKILL
};

struct Result {
  bool ran = false;        // false: never started (runJobs: a job it waits for failed)
  int exit_code = -1;      // the child's exit status, or -1 when a signal ended it
  int signal = 0;          // the signal that ended it, or 0
  bool timed_out = false;  // its time-out passed and it was sent SIGTERM
  double seconds = 0;      // wall time from start to end
  std::string output;      // stdout and stderr, when captured into a string

  // Exited with status 0 before its time-out.
  bool ok() const { return ran && exit_code == 0 && !timed_out; }
  // How it ended, for messages: "exit code 3", "killed by SIGSEGV", "timed out after 30 s
  // (killed by SIGTERM)", "not run".
  std::string describe() const;
};

// A signal's name, as "SIGSEGV"; "signal N" for one without a name.
std::string signalName(int signal);

// Runs one command to its end. Throws std::runtime_error when it cannot be started (no such
// program, an output file that cannot be opened).
Result run(const Command& command);

struct Job {
  Command command;
  std::vector<std::size_t> after;  // jobs earlier in the list that must succeed (ok()) first
};

// Something to do now and then while jobs run, between their ends (a progress display's clock).
struct Tick {
  double period = 0;           // seconds between calls; <= 0: none
  std::function<void()> call;  // on runJobs' thread; may throw, as `done` may
};

// Runs every job, at most `parallel` at once, starting them in list order as their `after` jobs
// succeed; a job whose `after` job failed is not started (Result::ran false). `done` is called on
// this thread as each job ends or is skipped, and `tick` every tick.period seconds while jobs
// run. Returns the results in job order.
//
// If a job cannot be started, or `done` or `tick` throws, the jobs still running are ended
// (SIGTERM, then SIGKILL after their grace) and waited for before the exception leaves: nothing is
// left behind.
std::vector<Result> runJobs(const std::vector<Job>& jobs, unsigned parallel,
                            const std::function<void(std::size_t, const Result&)>& done,
                            const Tick& tick = {});

}  // namespace fdit::process
