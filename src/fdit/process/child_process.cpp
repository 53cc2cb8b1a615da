#include "fdit/process/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "fdit/process/shell_quote.h"

extern char** environ;

namespace fdit::process {
namespace {

using Clock = std::chrono::steady_clock;
constexpr Clock::time_point kNever = Clock::time_point::max();

// `seconds` after `t`; kNever when that lies past the clock's range (a time-out of 1e12 s
// would otherwise wrap into the past and end the child at once).
Clock::time_point after(Clock::time_point t, double seconds) {
  const double room = std::chrono::duration<double>(kNever - t).count();
  if (!(seconds < room / 2)) return kNever;
  return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

void closeFd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

// A file descriptor that is readable once the process has ended, so poll() can wait for a
// child's end and its output at once; -1 where the kernel has no pidfd (then we poll on a tick).
int openPidFd(pid_t pid) {
#ifdef SYS_pidfd_open
  return static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
#else
  (void)pid;
  return -1;
#endif
}

// One started child and what we know of it so far.
struct Child {
  std::size_t job = 0;
  pid_t pid = -1;
  int pidfd = -1;
  int out = -1;  // the read end of its output pipe, or -1 (a file, or the pipe is closed)
  double grace = 0;
  Clock::time_point started, due = kNever;  // due: when it gets its next signal
  int next_signal = 0;                      // SIGTERM, then SIGKILL, then none (0)
  Result result;

  ~Child() {
    closeFd(pidfd);
    closeFd(out);
  }

  // Reads what the pipe holds now; closes it at its end.
  void readOutput() {
    char buf[65536];
    while (out >= 0) {
      const ssize_t n = read(out, buf, sizeof buf);
      if (n > 0) {
        result.output.append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || (errno != EINTR && errno != EAGAIN)) {
        closeFd(out);
      } else if (errno == EAGAIN) {
        return;
      }
    }
  }

  // Sends the signal that is due, if one is.
  void signalIfDue(Clock::time_point now) {
    if (now < due || next_signal == 0) return;
    kill(pid, next_signal);  // not reaped yet, so the pid is still this child's
    if (next_signal == SIGTERM) {
      result.timed_out = true;
      next_signal = SIGKILL;
      due = after(now, std::max(0.0, grace));
    } else {
      next_signal = 0;
      due = kNever;
    }
  }

  // True (and the result complete) once the child has ended and is reaped.
  bool reap(Clock::time_point now) {
    int status = 0;
    pid_t got;
    do {
      got = waitpid(pid, &status, WNOHANG);
    } while (got < 0 && errno == EINTR);
    if (got == 0) return false;
    // Whatever it wrote before it ended is in the pipe now; a process it started that still
    // holds the pipe open is not waited for.
    readOutput();
    closeFd(out);
    result.ran = true;
    result.seconds = std::chrono::duration<double>(now - started).count();
    if (got > 0 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (got > 0 && WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    return true;
  }
};

std::unique_ptr<Child> spawn(std::size_t job, const Command& c) {
  if (c.argv.empty()) throw std::runtime_error("cannot start a command without a program");
  const std::string what = shellQuote(c.argv.front());
  auto child = std::make_unique<Child>();
  child->job = job;
  child->grace = c.grace;

  int output = -1;  // the child's stdout and stderr, in us
  if (!c.output_file.empty()) {
    output = open(c.output_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (output < 0) {
      throw std::runtime_error("cannot write " + c.output_file + " for " + what + ": " +
                               std::strerror(errno));
    }
  } else {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) {
      throw std::runtime_error("cannot make a pipe for " + what + ": " + std::strerror(errno));
    }
    child->out = fds[0];
    output = fds[1];
    fcntl(child->out, F_SETFL, fcntl(child->out, F_GETFL) | O_NONBLOCK);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, output, 1);  // the copy drops O_CLOEXEC
  posix_spawn_file_actions_adddup2(&actions, output, 2);
  std::vector<char*> argv;
  for (const std::string& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  child->started = Clock::now();
  const int error = posix_spawnp(&child->pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  closeFd(output);
  if (error != 0) throw std::runtime_error("cannot start " + what + ": " + std::strerror(error));
  child->pidfd = openPidFd(child->pid);
  if (c.timeout > 0) {
    child->due = after(child->started, c.timeout);
    child->next_signal = SIGTERM;
  }
  return child;
}

// The children running now. Destroying it ends and reaps any still running, so an exception
// leaves no process behind.
class Children {
 public:
  Children() = default;
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;
  ~Children() { stop(); }

  std::size_t size() const { return children_.size(); }
  void start(std::size_t job, const Command& c) { children_.push_back(spawn(job, c)); }

  // Waits until at least one child has ended (reading output and sending due signals
  // meanwhile) and hands over those that have; or, at `until`, hands over none.
  std::vector<std::pair<std::size_t, Result>> wait(Clock::time_point until = kNever) {
    std::vector<std::pair<std::size_t, Result>> ended;
    while (ended.empty() && !children_.empty()) {
      waitForAnything(until);
      const auto now = Clock::now();
      for (auto it = children_.begin(); it != children_.end();) {
        Child& c = **it;
        c.readOutput();
        if (c.reap(now)) {
          ended.emplace_back(c.job, std::move(c.result));
          it = children_.erase(it);
          continue;
        }
        c.signalIfDue(now);
        ++it;
      }
      if (ended.empty() && now >= until) break;
    }
    return ended;
  }

 private:
  // Sleeps until a child ends, writes, or is due a signal, or until `until`.
  void waitForAnything(Clock::time_point until) {
    std::vector<pollfd> fds;
    auto due = until;
    bool tick = false;
    for (const auto& c : children_) {
      if (c->pidfd >= 0) {
        fds.push_back({c->pidfd, POLLIN, 0});
      } else {
        tick = true;
      }
      if (c->out >= 0) fds.push_back({c->out, POLLIN, 0});
      due = std::min(due, c->due);
    }
    int wait_ms = tick ? 10 : -1;
    if (due != kNever) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(due - Clock::now()).count();
      const int left_ms = static_cast<int>(std::clamp<long long>(left, 0, 1 << 30));
      wait_ms = wait_ms < 0 ? left_ms : std::min(wait_ms, left_ms);
    }
    if (poll(fds.data(), fds.size(), wait_ms) < 0 && errno != EINTR) {
      throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    }
  }

  void stop() noexcept {
    try {
      const auto now = Clock::now();
      for (auto& c : children_) {
        if (c->next_signal == 0) c->next_signal = SIGTERM;
        c->due = now;
      }
      while (!children_.empty()) wait();
    } catch (...) {
      // The children keep running; there is nothing better to do in a destructor.
    }
  }

  std::vector<std::unique_ptr<Child>> children_;
};

}  // namespace

std::string signalName(int signal) {
  if (const char* abbrev = sigabbrev_np(signal)) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(signal);
}

std::string Result::describe() const {
  if (!ran) return "not run";
  const std::string end =
      signal != 0 ? "killed by " + signalName(signal) : "exit code " + std::to_string(exit_code);
  if (!timed_out) return end;
  char text[64];
  std::snprintf(text, sizeof text, "timed out after %.1f s", seconds);
  return std::string(text) + " (" + end + ")";
}

Result run(const Command& command) {
  return runJobs({Job{command, {}}}, 1, [](std::size_t, const Result&) {}).front();
}

std::vector<Result> runJobs(const std::vector<Job>& jobs, unsigned parallel,
                            const std::function<void(std::size_t, const Result&)>& done,
                            const Tick& tick) {
  enum class State { kWaiting, kRunning, kFinished };
  std::vector<State> state(jobs.size(), State::kWaiting);
  std::vector<Result> results(jobs.size());
  std::size_t finished = 0;
  parallel = std::max(1u, parallel);
  auto finish = [&](std::size_t i, Result r) {
    results[i] = std::move(r);
    state[i] = State::kFinished;
    ++finished;
    done(i, results[i]);
  };

  Children running;
  const bool ticks = tick.period > 0 && tick.call;
  auto next_tick = ticks ? after(Clock::now(), tick.period) : kNever;
  while (finished < jobs.size()) {
    // Start or skip whatever is ready, in list order.
    for (std::size_t i = 0; i < jobs.size() && running.size() < parallel; ++i) {
      if (state[i] != State::kWaiting) continue;
      bool ready = true, failed = false;
      for (const std::size_t d : jobs[i].after) {
        if (d >= jobs.size()) throw std::runtime_error("a job waits for one that does not exist");
        if (state[d] != State::kFinished) ready = false;
        if (state[d] == State::kFinished && !results[d].ok()) failed = true;
      }
      if (failed) {
        finish(i, Result{});
        i = static_cast<std::size_t>(-1);  // a skip may unblock earlier jobs' dependants
        continue;
      }
      if (!ready) continue;
      running.start(i, jobs[i].command);
      state[i] = State::kRunning;
    }
    if (running.size() == 0) {
      if (finished < jobs.size()) {
        throw std::runtime_error("job dependencies form a cycle or point forward");
      }
      break;
    }
    for (auto& [i, r] : running.wait(next_tick)) finish(i, std::move(r));
    if (ticks && Clock::now() >= next_tick) {
      tick.call();
      next_tick = after(Clock::now(), tick.period);
    }
  }
  return results;
}

}  // namespace fdit::process
