#include "fdit/viz/gallery/job_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>

extern char** environ;

namespace fdit::viz::gallery {
namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const std::string& program, const Job& job) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : job.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(error));
  }
  return pid;
}

}  // namespace

std::vector<JobOutcome> runJobs(const std::string& program, const std::vector<Job>& jobs,
                                unsigned parallel,
                                const std::function<void(std::size_t, const JobOutcome&)>& done) {
  enum class State { kWaiting, kRunning, kFinished };
  std::vector<State> state(jobs.size(), State::kWaiting);
  std::vector<JobOutcome> outcome(jobs.size());
  std::vector<Clock::time_point> started(jobs.size());
  std::map<pid_t, std::size_t> running;
  std::size_t finished = 0;
  parallel = std::max(1u, parallel);

  auto finish = [&](std::size_t i, const JobOutcome& o) {
    outcome[i] = o;
    state[i] = State::kFinished;
    ++finished;
    done(i, o);
  };
  while (finished < jobs.size()) {
    // Start or skip whatever is ready, in list order.
    for (std::size_t i = 0; i < jobs.size() && running.size() < parallel; ++i) {
      if (state[i] != State::kWaiting) continue;
      bool ready = true, failed = false;
      for (std::size_t d : jobs[i].after) {
        if (state[d] != State::kFinished) ready = false;
        if (state[d] == State::kFinished && !outcome[d].ok) failed = true;
      }
      if (failed) {
        finish(i, JobOutcome{});
        i = static_cast<std::size_t>(-1);  // a skip may unblock earlier jobs' dependants
        continue;
      }
      if (!ready) continue;
      started[i] = Clock::now();
      running[spawn(program, jobs[i])] = i;
      state[i] = State::kRunning;
    }
    if (running.empty()) {
      if (finished < jobs.size()) {
        throw std::runtime_error("job dependencies form a cycle or point forward");
      }
      break;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t i = it->second;
    running.erase(it);
    JobOutcome o;
    o.ran = true;
    o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.ok = o.status == 0;
    o.seconds = std::chrono::duration<double>(Clock::now() - started[i]).count();
    finish(i, o);
  }
  return outcome;
}

}  // namespace fdit::viz::gallery
