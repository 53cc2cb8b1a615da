#include "fdit/bench/rank_test.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fdit::bench {

RankTest mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  RankTest t;
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  if (a.empty() || b.empty()) return t;
  // Every value with its sample (0: a, 1: b), sorted; a run of equal values shares the mean of
  // its ranks, and each run of length g adds g³ − g to the tie correction.
  std::vector<std::pair<double, int>> all;
  all.reserve(a.size() + b.size());
  for (double v : a) all.emplace_back(v, 0);
  for (double v : b) all.emplace_back(v, 1);
  for (const auto& [v, sample] : all) {
    if (std::isnan(v)) throw std::invalid_argument("mannWhitneyU: a sample holds NaN");
  }
  std::sort(all.begin(), all.end());
  double rank_sum_a = 0, ties = 0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;  // inf == inf holds
    const double mean_rank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2;
    for (std::size_t k = i; k < j; ++k) {
      if (all[k].second == 0) rank_sum_a += mean_rank;
    }
    const double g = static_cast<double>(j - i);
    ties += g * g * g - g;
    i = j;
  }
  const double n = n1 + n2;
  t.u = rank_sum_a - n1 * (n1 + 1) / 2;
  const double mean = n1 * n2 / 2;
  const double variance = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)));
  if (!(variance > 0)) return t;  // every value the same: nothing tells the samples apart
  const double d = t.u - mean;
  // The continuity correction moves U half a step toward the mean, never past it.
  const double corrected = d > 0 ? std::max(0.0, d - 0.5) : std::min(0.0, d + 0.5);
  t.z = corrected / std::sqrt(variance);
  t.p = std::min(1.0, std::erfc(std::fabs(t.z) / std::sqrt(2.0)));
  return t;
}

}  // namespace fdit::bench
