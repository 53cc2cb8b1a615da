#pragma once

// What the planner benchmarks share: running one measurement in a forked child (so that every
// child starts from the same state: no generator, cache or allocator left warm by the one
// before), the clocks a measurement reads, and the summary of ratios measured in pairs.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fdit::bench_programs {

// What one measured run reports back to the parent. Plain data: it crosses a pipe.
struct Measured {
  double wall = 0;        // seconds
  double cpu = 0;         // process CPU seconds (user + system, every thread)
  double thread_cpu = 0;  // CPU seconds of the thread that ran the planner
  std::uint64_t iterations = 0;
  std::uint64_t queries = 0;  // the planner's "nearest neighbour calls"
  double cost = -1;           // best cost at the end (or c_init), -1: none
  std::uint64_t bytes = 0;    // size of the file the run wrote, if any
  bool ok = false;            // false: the child failed (its message is on stderr)
};

// Runs `work` in a forked child and returns what it measured (ok = false when the child died
// or threw).
Measured inChild(const std::function<Measured()>& work);

// The clocks, read at the start and the end of a measured section.
struct ClockReading {
  double wall = 0, cpu = 0, thread_cpu = 0;
  static ClockReading now();
};
// Fills m.wall, m.cpu, m.thread_cpu with end - start.
void setElapsed(const ClockReading& start, const ClockReading& end, Measured& m);

// The median and the quartiles of ratios measured in pairs; `pairs` is their number.
struct Spread {
  double median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
  std::size_t pairs = 0;
};
Spread spreadOf(std::vector<double> ratios);
// "1.034x [1.012-1.051]" (median [q1-q3]), or "-" when there are none.
std::string formatSpread(const Spread& s);

double medianOf(std::vector<double> values);

}  // namespace fdit::bench_programs
