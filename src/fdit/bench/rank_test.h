#pragma once

// The two-sided Mann–Whitney U test (Wilcoxon rank-sum) of two independent samples, by the
// normal approximation with the tie correction and a continuity correction of 1/2 — what R's
// wilcox.test(exact = FALSE) and SciPy's mannwhitneyu(method = "asymptotic") compute, and
// close to the exact test from about 20 values a sample. Values may be +inf (an unsolved run's
// cost): they tie with each other above every finite value. NaN is not allowed.

#include <vector>

namespace fdit::bench {

struct RankTest {
  double u = 0;  // U of the first sample: pairs (a, b) with a > b, ties counting 1/2
  double z = 0;  // (U − n1 n2 / 2 ∓ 1/2) / σ, 0 when σ = 0
  double p = 1;  // two-sided; 1 when either sample is empty or every value ties
};

// Throws std::invalid_argument for a NaN.
RankTest mannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace fdit::bench
