#include "fdit/bench/cost_curves.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdit/common/infinity.h"

namespace fdit::bench {
namespace {

// P(B <= j) for B ~ Binomial(n, 1/2), summed in logs so that n in the thousands is fine.
double binomialHalfCdf(std::size_t n, std::size_t j) {
  double sum = 0;
  for (std::size_t i = 0; i <= j && i <= n; ++i) {
    const double log_term = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) -
                            std::lgamma(static_cast<double>(n - i) + 1.0) -
                            static_cast<double>(n) * std::log(2.0);
    sum += std::exp(log_term);
  }
  return sum;
}

}  // namespace

double costAt(const SolutionHistory& solutions, double t) {
  double cost = kInfinity;
  for (const auto& [time, c] : solutions) {
    if (time > t) break;
    cost = c;
  }
  return cost;
}

std::optional<std::pair<std::size_t, std::size_t>> medianInterval(std::size_t n,
                                                                  double confidence) {
  // [x_(l), x_(n+1-l)] (1-based) misses the median when fewer than l samples lie below it or
  // fewer than l above: probability 2 P(B <= l - 1). The largest l that keeps that within
  // 1 - confidence gives the narrowest such interval.
  const double tail = (1 - confidence) / 2;
  std::size_t l = 0;
  while (l + 1 <= n / 2 && binomialHalfCdf(n, l) <= tail) ++l;
  if (l == 0) return std::nullopt;
  return std::make_pair(l - 1, n - l);
}

MedianEstimate medianWithInterval(std::vector<double>& values, double confidence) {
  MedianEstimate m;
  if (values.empty()) return {kInfinity, kInfinity, kInfinity};
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  m.median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  m.lower = m.upper = m.median;
  if (const auto ranks = medianInterval(n, confidence)) {
    m.lower = values[ranks->first];
    m.upper = values[ranks->second];
  }
  return m;
}

std::vector<CurvePoint> costCurve(const std::vector<SolutionHistory>& runs, double until,
                                  double confidence) {
  std::vector<double> times;
  for (const SolutionHistory& run : runs) {
    for (const auto& [t, cost] : run) {
      if (t <= until) times.push_back(t);
    }
  }
  times.push_back(until);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());

  std::vector<CurvePoint> curve;
  std::vector<double> costs(runs.size());
  for (double t : times) {
    CurvePoint p;
    p.time = t;
    std::size_t solved = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      costs[i] = costAt(runs[i], t);
      solved += std::isfinite(costs[i]) ? 1 : 0;
    }
    p.solved = runs.empty() ? 0 : static_cast<double>(solved) / static_cast<double>(runs.size());
    p.cost = medianWithInterval(costs, confidence);
    curve.push_back(p);
  }
  return curve;
}

}  // namespace fdit::bench
