#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fdit/force/search_shape.h"

namespace fdit::force {
namespace {

double product(const std::vector<double>& v) {
  double p = 1;
  for (double x : v) p *= x;
  return p;
}

TEST(AxisScales, HandComputedIn2D) {
  // |F| / max = (1, 1/2); geometric mean sqrt(1/2): v = (sqrt 2, 1/sqrt 2).
  const double f[] = {2, -1};
  std::vector<double> v(2);
  axisScales(f, 2, 0.1, v.data());
  EXPECT_DOUBLE_EQ(v[0], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(v[1], 1 / std::sqrt(2.0));
}

TEST(AxisScales, FloorAndUnitProduct) {
  // (1, 0.01, 0) floors to (1, 0.1, 0.1); geometric mean 0.01^(1/3).
  const double f[] = {1, 0.01, 0};
  std::vector<double> v(3);
  axisScales(f, 3, 0.1, v.data());
  EXPECT_NEAR(v[0], 4.641588833612779, 1e-14);
  EXPECT_NEAR(v[1], 0.4641588833612779, 1e-15);
  EXPECT_NEAR(v[2], 0.4641588833612779, 1e-15);
  EXPECT_NEAR(product(v), 1.0, 1e-14);
}

TEST(AxisScales, SixteenDimensions) {
  // F_i = 2^-i: raw (1, .5, .25, .125, then the floor 0.1 twelve times); geometric mean
  // exp((ln 2^-6 + 12 ln 0.1) / 16) = 0.13712408783810362.
  std::vector<double> f(16), v(16);
  for (int i = 0; i < 16; ++i) f[i] = std::ldexp(1.0, -i);
  axisScales(f.data(), 16, 0.1, v.data());
  EXPECT_NEAR(v[0], 7.292664737217111, 1e-13);
  EXPECT_NEAR(v[1], 3.6463323686085554, 1e-13);
  EXPECT_NEAR(v[4], 0.7292664737217112, 1e-14);
  EXPECT_NEAR(v[15], 0.7292664737217112, 1e-14);
  EXPECT_NEAR(product(v), 1.0, 1e-13);

  // Components far below the double range of a product: the logs keep it exact.
  for (int i = 0; i < 16; ++i) f[i] = 1e-300 * (1 + i);
  axisScales(f.data(), 16, 1e-3, v.data());
  EXPECT_NEAR(product(v), 1.0, 1e-13);
  EXPECT_NEAR(v[15] / v[0], 16.0, 1e-12);
}

TEST(AxisScales, ZeroForceGivesTheBall) {
  std::vector<double> f(16, 0.0), v(16, 7.0);
  axisScales(f.data(), 16, 0.1, v.data());
  for (double x : v) EXPECT_EQ(x, 1.0);
}

TEST(AxisScales, RejectsBadInput) {
  const double f[] = {1, 2};
  const double inf[] = {1, INFINITY};
  double v[2];
  EXPECT_THROW(axisScales(f, 2, 0, v), std::invalid_argument);
  EXPECT_THROW(axisScales(f, 2, 1.5, v), std::invalid_argument);
  EXPECT_THROW(axisScales(inf, 2, 0.1, v), std::invalid_argument);
}

TEST(OrientedSpheroid, HandComputed) {
  // F = (3, 4), coherence 0.5: ratio 1 / max(0.1, 0.5) = 2; across = 2^(-1/2), along = 2^(1/2).
  const double f[] = {3, 4};
  double u[2];
  const Spheroid s = orientedSpheroid(f, 2, 0.5, 0.1, u);
  EXPECT_DOUBLE_EQ(u[0], 0.6);
  EXPECT_DOUBLE_EQ(u[1], 0.8);
  EXPECT_DOUBLE_EQ(s.across, 1 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.along, std::sqrt(2.0));

  // Full coherence in R^16: the floor caps the ratio at 1 / v_min = 10; across = 10^(-1/16),
  // along = 10^(15/16), along * across^15 = 1.
  std::vector<double> g(16, 0.0), w(16);
  g[5] = -2;
  const Spheroid t = orientedSpheroid(g.data(), 16, 1.0, 0.1, w.data());
  EXPECT_EQ(w[5], -1.0);
  EXPECT_NEAR(t.across, 0.8659643233600653, 1e-15);
  EXPECT_NEAR(t.along, 8.659643233600654, 1e-13);
  EXPECT_NEAR(t.along * std::pow(t.across, 15), 1.0, 1e-13);
}

TEST(OrientedSpheroid, ZeroForceOrNoCoherenceIsTheBall) {
  const double zero[] = {0, 0, 0};
  double u[3];
  const Spheroid s = orientedSpheroid(zero, 3, 0.7, 0.1, u);
  EXPECT_EQ(s.along, 1.0);
  EXPECT_EQ(s.across, 1.0);
  EXPECT_EQ(u[0], 1.0);
  const double f[] = {0, 5, 0};
  const Spheroid b = orientedSpheroid(f, 3, 0.0, 0.1, u);
  EXPECT_EQ(b.along, 1.0);
  EXPECT_EQ(b.across, 1.0);
  EXPECT_EQ(u[1], 1.0);
}

TEST(OrientedSpheroid, RejectsBadInput) {
  const double f[] = {1, 0};
  double u[2];
  EXPECT_THROW(orientedSpheroid(f, 2, 1.2, 0.1, u), std::invalid_argument);
  EXPECT_THROW(orientedSpheroid(f, 2, -0.1, 0.1, u), std::invalid_argument);
  EXPECT_THROW(orientedSpheroid(f, 2, 0.5, 0, u), std::invalid_argument);
}

}  // namespace
}  // namespace fdit::force
