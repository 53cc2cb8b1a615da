#pragma once

// Runs commands of one program side by side, each once the jobs it waits for have succeeded:
// the gallery's plans and renders on every core without a build system.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fdit::viz::gallery {

struct Job {
  std::vector<std::string> args;   // after the program
  std::vector<std::size_t> after;  // jobs (earlier in the list) that must succeed first
  std::string log;                 // receives the job's stdout and stderr
};

struct JobOutcome {
  bool ran = false;    // false: a job it waits for failed, so it was skipped
  bool ok = false;     // exited with status 0
  int status = -1;     // exit status, or -1 when killed or not started
  double seconds = 0;  // wall time
};

// Runs every job, at most `parallel` at once, calling `done` (on this thread) as each ends or
// is skipped. Returns the outcomes in job order. Throws std::runtime_error if a process cannot
// be started at all.
std::vector<JobOutcome> runJobs(const std::string& program, const std::vector<Job>& jobs,
                                unsigned parallel,
                                const std::function<void(std::size_t, const JobOutcome&)>& done);

}  // namespace fdit::viz::gallery
