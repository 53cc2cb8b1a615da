#pragma once

// What the drawing benchmarks print for a set of times: the median and the whole spread
// (min..max), and the machine's load beside it (a number measured beside a build is no
// evidence, so every table says what ran with it).

#include <algorithm>
#include <fstream>
#include <vector>

namespace fdit::bench_programs {

struct MedianRange {
  double median = 0, lo = 0, hi = 0;
};

// Of a non-empty set.
inline MedianRange medianRange(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

// The 1-minute load average, -1 when /proc cannot say.
inline double loadAverage() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  in >> load;
  return load;
}

}  // namespace fdit::bench_programs
