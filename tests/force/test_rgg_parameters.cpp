#include <gtest/gtest.h>

#include <cmath>

#include "fdit/force/rgg_parameters.h"

namespace fdit::force {
namespace {

TEST(UnitBallVolume, KnownValues) {
  EXPECT_DOUBLE_EQ(unitBallVolume(1), 2.0);
  EXPECT_DOUBLE_EQ(unitBallVolume(2), M_PI);
  EXPECT_DOUBLE_EQ(unitBallVolume(3), 4.0 / 3.0 * M_PI);
  EXPECT_DOUBLE_EQ(unitBallVolume(16), 0.23533063035889312);  // pi^8 / 8!
}

// By hand, rewire factor 1.001, q = 200 (ln 200 = 5.298317366548036):
//   n = 2:  1.001 * e * 1.5    * 5.2983 = 21.625 -> 22
//   n = 16: 1.001 * e * 1.0625 * 5.2983 = 15.318 -> 16
//   n = 2, q = 2: 1.001 * e * 1.5 * ln 2 = 2.829 -> 3
TEST(NearestCount, PaperEquation2) {
  EXPECT_EQ(nearestCount(200, 2, 1.001), 22u);
  EXPECT_EQ(nearestCount(200, 16, 1.001), 16u);
  EXPECT_EQ(nearestCount(2, 2, 1.001), 3u);
  EXPECT_EQ(nearestCount(1, 2, 1.001), 1u);  // log 1 = 0: still one neighbour
  EXPECT_EQ(nearestCount(0, 2, 1.001), 1u);
  EXPECT_THROW(nearestCount(10, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(nearestCount(10, 2, 0.0), std::invalid_argument);
}

// OMPL's integer constant floor(e + e/n): 4 in R^2, 3 in R^4 and R^8, 2 in R^16. At q = 202
// (the first batch with start and goal): 1.001 * 3 * ln 202 = 15.95 -> 16 in R^4 and R^8,
// 1.001 * 2 * ln 202 = 10.63 -> 11 in R^16, against the paper's 19 / 17 / 16.
TEST(NearestCount, OmplsIntegerConstant) {
  const auto ompl = NearestCountConstant::kOmplInteger;
  EXPECT_EQ(nearestCount(202, 4, 1.001, ompl), 16u);
  EXPECT_EQ(nearestCount(202, 8, 1.001, ompl), 16u);
  EXPECT_EQ(nearestCount(202, 16, 1.001, ompl), 11u);
  EXPECT_EQ(nearestCount(202, 2, 1.001, ompl), 22u);  // 1.001 * 4 * ln 202 = 21.27
  EXPECT_EQ(nearestCount(202, 4, 1.001), 19u);
  EXPECT_EQ(nearestCount(202, 8, 1.001), 17u);
  EXPECT_EQ(nearestCount(202, 16, 1.001), 16u);
  EXPECT_EQ(nearestCount(1, 16, 1.001, ompl), 1u);
}

// By hand: n = 2, q = 200, unit square: 2 * 1.001 * (1.5 / pi * ln 200 / 200)^(1/2)
//   = 2.002 * (0.4774648 * 0.0264916)^(1/2) = 2.002 * 0.1124669 = 0.2251587.
TEST(ConnectionRadius, PaperEquation1) {
  EXPECT_NEAR(connectionRadius(200, 2, 1.001, 1.0), 0.22515871055862755, 1e-14);
  EXPECT_NEAR(connectionRadius(200, 16, 1.001, 1.0), 1.7531697821762322, 1e-13);
  // R^4, measure 3.5, q = 1000, factor 1: 2 * (1.25 * 3.5 / (pi^2 / 2) * ln 1000 / 1000)^(1/4)
  EXPECT_NEAR(connectionRadius(1000, 4, 1.0, 3.5), 0.5594886857326635, 1e-14);
  EXPECT_TRUE(std::isinf(connectionRadius(1, 4, 1.0, 1.0)));
  EXPECT_THROW(connectionRadius(10, 4, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace fdit::force
