#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "fdit/force/charge_set.h"
#include "fdit/force/coulomb.h"

namespace fdit::force {
namespace {

ChargeSet charges(std::size_t n, const std::vector<double>& positions,
                  const std::vector<std::int8_t>& signs) {
  return ChargeSet{n, signs.size(), positions.data(), signs.data()};
}

TEST(CoulombForce, HandComputedIn2D) {
  // Valid at (2, 0), invalid at (0, 1), falloff 1: r_min = 1, so the units are those of the
  // invalid charge. Valid: (1, 0) * (1/2)^1; invalid: -(0, 1) * 1.
  const double x[] = {0, 0};
  const std::vector<double> pos = {2, 0, 0, 1};
  const std::vector<std::int8_t> signs = {+1, -1};
  double f[2], each[4];
  const ForceResult r = coulombForce(x, charges(2, pos, signs), ForceOptions{}, f, each);
  EXPECT_DOUBLE_EQ(f[0], 0.5);
  EXPECT_DOUBLE_EQ(f[1], -1.0);
  EXPECT_DOUBLE_EQ(each[0], 0.5);
  EXPECT_DOUBLE_EQ(each[1], 0.0);
  EXPECT_DOUBLE_EQ(each[2], 0.0);
  EXPECT_DOUBLE_EQ(each[3], -1.0);
  EXPECT_EQ(r.nearest_distance, 1.0);
  EXPECT_EQ(r.coincident, 0u);
  EXPECT_NEAR(r.coherence, 0.7453559924999299, 1e-15);  // |(0.5, -1)| / (0.5 + 1)
}

TEST(CoulombForce, FalloffPower) {
  // R^3 with the paper's p = n - 1 = 2: valid at (1, 0, 0) and (0, 0, 3). The far one weighs
  // (1/3)^2 of the near one.
  const double x[] = {0, 0, 0};
  const std::vector<double> pos = {1, 0, 0, 0, 0, 3};
  const std::vector<std::int8_t> signs = {+1, +1};
  ForceOptions options;
  options.falloff = 2;
  double f[3];
  coulombForce(x, charges(3, pos, signs), options, f);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
  EXPECT_DOUBLE_EQ(f[2], 1.0 / 9.0);
}

// In R^16 with p = 15, r^15 leaves the double range at r = 1e-22 (underflow) and 1e22
// (overflow), where a literal 1 / r^15 gives inf or 0. Scaled by r_min^15 the force is the
// same as for any distance pair with ratio 2: the near valid charge 1, the far invalid one
// -(1/2)^15 = -3.0517578125e-05.
TEST(CoulombForce, StaysExactWhereRToTheNMinusOneLeavesTheDoubleRange) {
  ASSERT_EQ(std::pow(1e-22, 15), 0.0);
  ASSERT_TRUE(std::isinf(std::pow(2e22, 15)));
  for (const double scale : {1e-22, 1e22}) {
    std::vector<double> x(16, 0.0), pos(32, 0.0), f(16), each(32);
    pos[0] = scale;           // valid, on axis 0
    pos[16 + 1] = 2 * scale;  // invalid, on axis 1
    const std::vector<std::int8_t> signs = {+1, -1};
    ForceOptions options;
    options.falloff = 15;
    const ForceResult r =
        coulombForce(x.data(), charges(16, pos, signs), options, f.data(), each.data());
    EXPECT_DOUBLE_EQ(f[0], 1.0);
    EXPECT_DOUBLE_EQ(f[1], -3.0517578125e-05);
    for (int i = 2; i < 16; ++i) EXPECT_EQ(f[i], 0.0);
    EXPECT_DOUBLE_EQ(each[0], 1.0);
    EXPECT_DOUBLE_EQ(each[17], -3.0517578125e-05);
    EXPECT_EQ(r.nearest_distance, scale);
  }
}

TEST(CoulombForce, CoincidentChargeContributesNothingAndIsCounted) {
  const double x[] = {1, 1};
  const std::vector<double> pos = {1, 1, 1, 3};  // one on x, one valid at distance 2 above
  const std::vector<std::int8_t> signs = {-1, +1};
  double f[2], each[4] = {9, 9, 9, 9};
  const ForceResult r = coulombForce(x, charges(2, pos, signs), ForceOptions{}, f, each);
  EXPECT_EQ(r.coincident, 1u);
  EXPECT_EQ(r.nearest_distance, 2.0);  // the smallest nonzero distance
  EXPECT_EQ(each[0], 0.0);
  EXPECT_EQ(each[1], 0.0);
  EXPECT_DOUBLE_EQ(f[0], 0.0);
  EXPECT_DOUBLE_EQ(f[1], 1.0);

  // Only coincident charges: no force, no units.
  const std::vector<double> on_x = {1, 1};
  const std::vector<std::int8_t> one = {+1};
  const ForceResult none = coulombForce(x, charges(2, on_x, one), ForceOptions{}, f);
  EXPECT_EQ(none.nearest_distance, 0.0);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
  EXPECT_EQ(none.coherence, 0.0);
}

TEST(CoulombForce, GoalPullIsInTheChargesUnits) {
  // One valid charge at (0, 2) (r_min = 2, p = 1) and the goal at (3, 0). Unscaled: charge
  // (0, 1/2), unit pull (1, 0). Times r_min^p = 2: (0, 1) and (2, 0).
  const double x[] = {0, 0};
  const double goal[] = {3, 0};
  const std::vector<double> pos = {0, 2};
  const std::vector<std::int8_t> signs = {+1};
  ForceOptions options;
  options.goal = goal;
  double f[2], each[2], pull[2];
  const ForceResult r = coulombForce(x, charges(2, pos, signs), options, f, each, pull);
  EXPECT_DOUBLE_EQ(f[0], 2.0);
  EXPECT_DOUBLE_EQ(f[1], 1.0);
  EXPECT_DOUBLE_EQ(pull[0], 2.0);
  EXPECT_DOUBLE_EQ(pull[1], 0.0);
  EXPECT_DOUBLE_EQ(each[1], 1.0);
  EXPECT_DOUBLE_EQ(r.coherence, 1.0);  // of the charges alone

  // Normalised: everything scaled by 1 / |(2, 1)| = 1 / sqrt(5).
  options.normalise = Normalisation::kAfterPull;
  const ForceResult u = coulombForce(x, charges(2, pos, signs), options, f, each, pull);
  EXPECT_DOUBLE_EQ(f[0], 2 / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(f[1], 1 / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(each[1], 1 / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(pull[0], 2 / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(u.normalisation, 1 / std::sqrt(5.0));

  // No charges: the pull alone, of magnitude 1.
  const ChargeSet empty{2, 0, nullptr, nullptr};
  options.normalise = Normalisation::kOff;
  coulombForce(x, empty, options, f);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
}

TEST(CoulombForce, NormalisedToUnitLength) {
  const double x[] = {0, 0};
  const std::vector<double> pos = {2, 0, 0, 1};
  const std::vector<std::int8_t> signs = {+1, -1};
  ForceOptions options;
  options.normalise = Normalisation::kAfterPull;
  double f[2];
  coulombForce(x, charges(2, pos, signs), options, f);
  EXPECT_DOUBLE_EQ(f[0], 0.5 / std::sqrt(1.25));
  EXPECT_DOUBLE_EQ(f[1], -1 / std::sqrt(1.25));
}

// The authors' order: the charges' sum to unit length, a unit pull added, the sum to unit
// length again. One valid charge at (0, 2) and the goal at (3, 0): F / |F| = (0, 1), plus
// (1, 0), over sqrt(2). After the pull (the other order) the same charge is (0, 1) in r_min
// units against a pull of (2, 0): the pull counts twice as much.
TEST(CoulombForce, NormalisedBeforeThePullTheChargesWeighAsMuchAsThePull) {
  const double x[] = {0, 0};
  const double goal[] = {3, 0};
  const std::vector<double> pos = {0, 2};
  const std::vector<std::int8_t> signs = {+1};
  ForceOptions options;
  options.goal = goal;
  options.normalise = Normalisation::kBeforePull;
  double f[2], each[2], pull[2];
  const ForceResult r = coulombForce(x, charges(2, pos, signs), options, f, each, pull);
  const double h = 1 / std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(f[0], h);
  EXPECT_DOUBLE_EQ(f[1], h);
  EXPECT_DOUBLE_EQ(each[0], 0.0);
  EXPECT_DOUBLE_EQ(each[1], h);  // the contributions and the pull still add up to f
  EXPECT_DOUBLE_EQ(pull[0], h);
  EXPECT_DOUBLE_EQ(r.normalisation, 1.0 * h);  // 1 / |F| = 1 (r_min units), then 1 / sqrt(2)

  // Many charges on one side weigh no more than one: ten at (0, 2) give the same direction.
  std::vector<double> many;
  for (int i = 0; i < 10; ++i) many.insert(many.end(), {0.0, 2.0});
  const std::vector<std::int8_t> plus(10, +1);
  coulombForce(x, charges(2, many, plus), options, f);
  EXPECT_DOUBLE_EQ(f[0], h);
  EXPECT_DOUBLE_EQ(f[1], h);

  // No charges: the pull alone, unit length.
  const ChargeSet empty{2, 0, nullptr, nullptr};
  coulombForce(x, empty, options, f);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[1], 0.0);
}

// Given distances replace the Euclidean ones in the falloff, not in the vector: with p = 1,
// F_i = s_i (x_i - x) / d_i^2. A charge at (1, 0) with d = 2 and one at (0, 1) with d = 1:
// (1, 0) / 4 and (0, 1) / 1, in units of d_min = 1. With d = r it is the plain law, bit for bit.
TEST(CoulombForce, GivenDistancesWeighTheChargesInstead) {
  const double x[] = {0, 0};
  const std::vector<double> pos = {1, 0, 0, 1};
  const std::vector<std::int8_t> signs = {+1, +1};
  ForceOptions options;
  const double d[] = {2, 1};
  options.distances = d;
  double f[2], each[4];
  const ForceResult r = coulombForce(x, charges(2, pos, signs), options, f, each);
  EXPECT_DOUBLE_EQ(f[0], 0.25);
  EXPECT_DOUBLE_EQ(f[1], 1.0);
  EXPECT_DOUBLE_EQ(r.nearest_distance, 1.0);
  // |F_i| = (x_i - x) / d_i^2 * d_min: 1/4 and 1; coherence |(1/4, 1)| / (5/4).
  EXPECT_DOUBLE_EQ(r.coherence, std::sqrt(1.0625) / 1.25);

  const std::vector<double> odd = {0.3, -0.7, 1.9, 0.2};
  const std::vector<std::int8_t> mixed = {+1, -1};
  const double euclidean[] = {std::sqrt(0.3 * 0.3 + 0.7 * 0.7), std::sqrt(1.9 * 1.9 + 0.2 * 0.2)};
  options.distances = euclidean;
  options.falloff = 3;
  double g[2], h[2];
  coulombForce(x, charges(2, odd, mixed), options, g);
  options.distances = nullptr;
  coulombForce(x, charges(2, odd, mixed), options, h);
  EXPECT_EQ(g[0], h[0]);
  EXPECT_EQ(g[1], h[1]);

  const double zero[] = {0, 1};  // a coincident charge adds nothing and is counted
  options.distances = zero;
  options.falloff = 1;
  EXPECT_EQ(coulombForce(x, charges(2, pos, signs), options, f).coincident, 1u);
}

TEST(CoulombForce, RejectsABadFalloff) {
  const double x[] = {0};
  const ChargeSet empty{1, 0, nullptr, nullptr};
  double f[1];
  ForceOptions options;
  options.falloff = -1;
  EXPECT_THROW(coulombForce(x, empty, options, f), std::invalid_argument);
  options.falloff = std::nan("");
  EXPECT_THROW(coulombForce(x, empty, options, f), std::invalid_argument);
}

TEST(InvalidShare, CountsNegativeCharges) {
  const std::vector<std::int8_t> signs = {+1, -1, -1, +1, +1, +1, -1, +1};
  EXPECT_DOUBLE_EQ(invalidShare(ChargeSet{2, signs.size(), nullptr, signs.data()}), 3.0 / 8.0);
  EXPECT_EQ(invalidShare(ChargeSet{2, 0, nullptr, nullptr}), 0.0);
}

}  // namespace
}  // namespace fdit::force
