#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/nn/metric.h"

namespace fdit::nn {
namespace {

TEST(Metric, HandComputedIn2D) {
  const double x[] = {1, 2};
  const double y[] = {4, 6};  // w = (3, 4)
  const Metric e = Metric::euclidean(2);
  EXPECT_EQ(e.squaredDistance(x, y), 25.0);
  EXPECT_EQ(e.distance(x, y), 5.0);
  EXPECT_EQ(e.lowerFactor(), 1.0);
  EXPECT_EQ(e.upperFactor(), 1.0);

  // ((1-4)/3)^2 + ((2-6)/0.5)^2 = 1 + 64
  const double v[] = {3, 0.5};
  const Metric a = Metric::axisWeighted(v, 2);
  EXPECT_DOUBLE_EQ(a.squaredDistance(x, y), 65.0);
  EXPECT_DOUBLE_EQ(a.lowerFactor(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.upperFactor(), 2.0);

  // u = (1, 0) (given unnormalised), along 2, across 0.5: 3^2/4 + 4^2/0.25 = 2.25 + 64
  const double u[] = {2, 0};
  const Metric o = Metric::oriented(u, 2, 2, 0.5);
  EXPECT_DOUBLE_EQ(o.squaredDistance(x, y), 66.25);
  EXPECT_DOUBLE_EQ(o.direction()[0], 1.0);
  EXPECT_DOUBLE_EQ(o.lowerFactor(), 0.5);
  EXPECT_DOUBLE_EQ(o.upperFactor(), 2.0);

  // w on the long axis: only `along` counts, 25 / 5^2 = 1; and symmetric in its arguments.
  const double diagonal[] = {3, 4};
  const Metric on_axis = Metric::oriented(diagonal, 2, 5, 0.1);
  EXPECT_NEAR(on_axis.squaredDistance(x, y), 1.0, 1e-12);
  EXPECT_EQ(on_axis.squaredDistance(x, y), on_axis.squaredDistance(y, x));
}

// The arm's joints: x = (0, 0) puts them at (1, 0) and (2, 0); y = (pi/2, 0) at (0, 1) and
// (0, 2). The joint gaps are sqrt(2) and sqrt(8), so d = 3 sqrt(2); weights (1, 2) give
// sqrt(2) + 2 sqrt(8) = 5 sqrt(2). A full turn of the first joint is no distance at all.
TEST(Metric, PlanarArmHandComputedIn2D) {
  const double pi = std::acos(-1.0);
  const double x[] = {0, 0};
  const double y[] = {pi / 2, 0};
  const Metric arm = Metric::planarArm(nullptr, 2);
  EXPECT_EQ(arm.kind(), Metric::Kind::kPlanarArm);
  EXPECT_NEAR(arm.squaredDistance(x, y), 18.0, 1e-12);
  EXPECT_NEAR(arm.distance(x, y), 3 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(arm.squaredDistance(x, y), arm.squaredDistance(y, x));
  EXPECT_EQ(arm.squaredDistance(x, x), 0.0);
  const double w[] = {1, 2};
  EXPECT_NEAR(Metric::planarArm(w, 2).squaredDistance(x, y), 50.0, 1e-12);
  const double turned[] = {2 * pi, 0};
  EXPECT_NEAR(arm.distance(x, turned), 0.0, 1e-12);
  // The second coordinate bends only the second link: the first joint stays where it was.
  const double bent[] = {0, pi};  // joints (1, 0) and (0, 0)
  EXPECT_NEAR(arm.distance(x, bent), 2.0, 1e-12);
  EXPECT_EQ(arm.lowerFactor(), 0.0);
  EXPECT_THROW(Metric::planarArm(std::vector<double>{1, 0}.data(), 2), std::invalid_argument);
}

TEST(Metric, HandComputedIn16D) {
  std::vector<double> zero(16, 0.0), ones(16, 1.0);
  EXPECT_EQ(Metric::euclidean(16).squaredDistance(zero.data(), ones.data()), 16.0);

  // v = 2 on the first eight axes, 1/2 on the rest (product 1): 8/4 + 8*4 = 34
  std::vector<double> v(16, 2.0);
  for (int i = 8; i < 16; ++i) v[i] = 0.5;
  EXPECT_DOUBLE_EQ(Metric::axisWeighted(v.data(), 16).squaredDistance(zero.data(), ones.data()),
                   34.0);

  // u = e_3, along 4, across 1/2, w = 2 e_3 + e_10: 4/16 + 1/0.25 = 4.25
  std::vector<double> u(16, 0.0), w(16, 0.0);
  u[3] = 1;
  w[3] = 2;
  w[10] = 1;
  EXPECT_DOUBLE_EQ(Metric::oriented(u.data(), 16, 4, 0.5).squaredDistance(zero.data(), w.data()),
                   4.25);
}

// The spheroid formula as the task states it, |w|^2/across^2 + (1/along^2 - 1/across^2)(u.w)^2,
// agrees with the implementation's cancellation-free form; and every metric keeps its bounds.
TEST(Metric, MatchesTheStatedFormulaAndItsBounds) {
  StableRng rng(3);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 2 + rng.next() % 15;
    std::vector<double> x(n), y(n), u(n), v(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = rng.uniform(-1, 1);
      y[i] = rng.uniform(-1, 1);
      u[i] = rng.uniform(-1, 1);
      v[i] = std::pow(10.0, rng.uniform(-1, 1));
    }
    const double along = std::pow(10.0, rng.uniform(-1, 1));
    const double across = std::pow(10.0, rng.uniform(-1, 1));
    const Metric o = Metric::oriented(u.data(), n, along, across);
    double w2 = 0, t = 0, u2 = 0;
    for (std::size_t i = 0; i < n; ++i) u2 += u[i] * u[i];
    for (std::size_t i = 0; i < n; ++i) {
      w2 += (x[i] - y[i]) * (x[i] - y[i]);
      t += u[i] / std::sqrt(u2) * (x[i] - y[i]);
    }
    const double stated =
        w2 / (across * across) + (1 / (along * along) - 1 / (across * across)) * t * t;
    EXPECT_NEAR(o.squaredDistance(x.data(), y.data()), stated, 1e-9 * (1 + stated));

    const double de = std::sqrt(w2);
    for (const Metric& m : {Metric::euclidean(n), Metric::axisWeighted(v.data(), n), o}) {
      const double d = m.distance(x.data(), y.data());
      EXPECT_LE(m.lowerFactor() * de, d * (1 + 1e-12));
      EXPECT_GE(m.upperFactor() * de, d * (1 - 1e-12));
    }
  }
}

TEST(Metric, RejectsBadShapes) {
  const double bad_v[] = {1, 0};
  const double inf_v[] = {1, std::numeric_limits<double>::infinity()};
  const double zero[] = {0, 0};
  const double u[] = {1, 0};
  EXPECT_THROW(Metric::euclidean(0), std::invalid_argument);
  EXPECT_THROW(Metric::euclidean(kMaxDimension + 1), std::invalid_argument);
  EXPECT_THROW(Metric::axisWeighted(bad_v, 2), std::invalid_argument);
  EXPECT_THROW(Metric::axisWeighted(inf_v, 2), std::invalid_argument);
  EXPECT_THROW(Metric::oriented(zero, 2, 1, 1), std::invalid_argument);
  EXPECT_THROW(Metric::oriented(u, 2, 0, 1), std::invalid_argument);
  EXPECT_THROW(Metric::oriented(u, 2, 1, -1), std::invalid_argument);
}

}  // namespace
}  // namespace fdit::nn
