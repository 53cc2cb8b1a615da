// The Mann–Whitney U test against values worked out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "fdit/bench/rank_test.h"

namespace fdit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(MannWhitney, SeparatedSamplesByHand) {
  // 1..5 against 6..10: U = 0, mean 12.5, σ² = 5·5·11/12 = 22.917, z = (0 − 12.5 + 0.5)/4.7871
  // = −2.5067, p = erfc(2.5067/√2) = 0.012186 (the exact test: 2/252 = 0.0079).
  const bench::RankTest t = bench::mannWhitneyU({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_DOUBLE_EQ(t.u, 0);
  EXPECT_NEAR(t.z, -2.506718, 1e-6);
  EXPECT_NEAR(t.p, 0.0121858, 1e-6);
  // Swapped, the same p and the opposite z; U becomes n1 n2 − U.
  const bench::RankTest s = bench::mannWhitneyU({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(s.u, 25);
  EXPECT_NEAR(s.z, 2.506718, 1e-6);
  EXPECT_NEAR(s.p, t.p, 1e-12);
}

TEST(MannWhitney, TiesAndInfinitiesShareTheirMeanRank) {
  // a = {1, 2, 2, 3, inf}, b = {2, 3, 3, inf, inf}. Ranks: 1 → 1; the three 2s → 3; the three
  // 3s → 6; the three infs → 9. R_a = 1 + 3 + 3 + 6 + 9 = 22, U = 22 − 15 = 7. Ties: three
  // groups of three, Σ(g³ − g) = 72; σ² = 25/12 · (11 − 72/90) = 21.25; z = (7 − 12.5 + 0.5) /
  // √21.25 = −1.08465; p = 0.27808.
  const bench::RankTest t = bench::mannWhitneyU({1, 2, 2, 3, kInf}, {2, 3, 3, kInf, kInf});
  EXPECT_DOUBLE_EQ(t.u, 7);
  EXPECT_NEAR(t.z, -1.084652, 1e-6);
  EXPECT_NEAR(t.p, 0.278076, 1e-6);
}

TEST(MannWhitney, ClassicSixAgainstSix) {
  // {3, 4, 2, 6, 2, 5} against {9, 7, 5, 10, 6, 8}: the 2s rank 1.5, the 5s 5.5, the 6s 7.5;
  // R_a = 1.5 + 1.5 + 3 + 4 + 5.5 + 7.5 = 23, U = 23 − 21 = 2; Σ(g³ − g) = 18; σ² = 36/12 ·
  // (13 − 18/132) = 38.591; z = (2 − 18 + 0.5)/6.2122 = −2.49511; p = 0.012592.
  const bench::RankTest t = bench::mannWhitneyU({3, 4, 2, 6, 2, 5}, {9, 7, 5, 10, 6, 8});
  EXPECT_DOUBLE_EQ(t.u, 2);
  EXPECT_NEAR(t.z, -2.495107, 1e-6);
  EXPECT_NEAR(t.p, 0.0125919, 1e-6);
}

TEST(MannWhitney, EqualSamplesAndDegenerateOnesGiveOne) {
  // The same values: U = n1 n2 / 2, the correction keeps z at 0.
  const bench::RankTest same = bench::mannWhitneyU({1.1, 2.2, 3.3, 4.4}, {1.1, 2.2, 3.3, 4.4});
  EXPECT_DOUBLE_EQ(same.u, 8);
  EXPECT_DOUBLE_EQ(same.z, 0);
  EXPECT_DOUBLE_EQ(same.p, 1);
  EXPECT_DOUBLE_EQ(bench::mannWhitneyU({kInf, kInf}, {kInf, kInf, kInf}).p, 1);  // all unsolved
  EXPECT_DOUBLE_EQ(bench::mannWhitneyU({}, {1, 2}).p, 1);
  EXPECT_THROW(bench::mannWhitneyU({std::nan("")}, {1}), std::invalid_argument);
}

TEST(MannWhitney, LargeShiftedSamplesAreSignificant) {
  // 100 values against the same shifted by 30 of 100 ranks: far below 0.01, and symmetric.
  std::vector<double> a, b;
  for (int i = 0; i < 100; ++i) {
    a.push_back(i);
    b.push_back(i + 30);
  }
  const bench::RankTest t = bench::mannWhitneyU(a, b);
  // U counts the pairs with a_i > b_j, i.e. i > j + 30, and half of the 70 ties i = j + 30:
  // Σ_{i=31}^{99} (i − 30) + 70/2 = 2415 + 35 = 2450.
  EXPECT_DOUBLE_EQ(t.u, 2450);
  EXPECT_LT(t.p, 1e-5);
  EXPECT_NEAR(bench::mannWhitneyU(b, a).p, t.p, 1e-15);
}

}  // namespace
}  // namespace fdit
