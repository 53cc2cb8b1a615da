#pragma once

// The statistics behind the paper's Fig. 6, over repeated runs of one planner on one problem,
// each run given by its solution history (RunResult::solutions, `fdit plan --json`): at every
// moment, the share of runs solved and the median best cost with a nonparametric confidence
// interval for it (order statistics, from the binomial distribution's tails). A run not
// yet solved counts as infinite cost, so the median exists once more than half are solved.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace fdit::bench {

using SolutionHistory = std::vector<std::pair<double, double>>;  // (seconds, cost), improving

// The run's best cost at time t: its last solution at or before t; +inf before the first.
double costAt(const SolutionHistory& solutions, double t);

// 0-based ranks (lo, hi) into n sorted samples such that [x_lo, x_hi] holds the median with
// probability at least `confidence` (the binomial distribution's tails, split evenly); nullopt
// when n is too small for that confidence.
std::optional<std::pair<std::size_t, std::size_t>> medianInterval(std::size_t n, double confidence);

// The median of `values` and its interval at `confidence` (lower = upper = median when n is
// too small); +inf where the ranks reach infinite values. `values` is sorted in place.
struct MedianEstimate {
  double median = 0, lower = 0, upper = 0;
};
MedianEstimate medianWithInterval(std::vector<double>& values, double confidence);

struct CurvePoint {
  double time = 0;
  double solved = 0;  // share of runs with a solution, 0..1
  MedianEstimate cost;
};

// The curves from just after 0 to `until`: a point at every moment one of the runs improved
// (each holds from then to the next point) and one at `until`.
std::vector<CurvePoint> costCurve(const std::vector<SolutionHistory>& runs, double until,
                                  double confidence);

}  // namespace fdit::bench
