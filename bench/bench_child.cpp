#include "bench_child.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>

namespace fdit::bench_programs {
namespace {

double seconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

double clockSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The q-quantile of sorted values, linear between ranks.
double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Measured inChild(const std::function<Measured()>& work) {
  std::fflush(stdout);
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Measured m;
    try {
      m = work();
      m.ok = true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "a benchmark child failed: %s\n", e.what());
    }
    if (write(fds[1], &m, sizeof m) != sizeof m) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  Measured m;
  if (read(fds[0], &m, sizeof m) != sizeof m) m.ok = false;
  close(fds[0]);
  waitpid(pid, nullptr, 0);
  return m;
}

ClockReading ClockReading::now() {
  ClockReading r;
  r.wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  r.cpu = seconds(u.ru_utime) + seconds(u.ru_stime);
  r.thread_cpu = clockSeconds(CLOCK_THREAD_CPUTIME_ID);
  return r;
}

void setElapsed(const ClockReading& start, const ClockReading& end, Measured& m) {
  m.wall = end.wall - start.wall;
  m.cpu = end.cpu - start.cpu;
  m.thread_cpu = end.thread_cpu - start.thread_cpu;
}

Spread spreadOf(std::vector<double> ratios) {
  Spread s;
  s.pairs = ratios.size();
  if (ratios.empty()) return s;
  std::sort(ratios.begin(), ratios.end());
  s.median = quantile(ratios, 0.5);
  s.q1 = quantile(ratios, 0.25);
  s.q3 = quantile(ratios, 0.75);
  s.min = ratios.front();
  s.max = ratios.back();
  return s;
}

std::string formatSpread(const Spread& s) {
  if (s.pairs == 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3fx [%.3f-%.3f]", s.median, s.q1, s.q3);
  return buf;
}

double medianOf(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return quantile(values, 0.5);
}

}  // namespace fdit::bench_programs
