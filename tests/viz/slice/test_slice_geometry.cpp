// Slice maths: which samples are on a slice, box and ellipsoid cross-sections (both trace
// models, up to R^16), projections and the default axes.

#include <gtest/gtest.h>

#include <cmath>

#include "fdit/common/rng.h"
#include "fdit/viz/slice/slice_geometry.h"

namespace fdit::viz {
namespace {

Slice sliceOf(std::size_t i, std::size_t j, std::vector<double> through, double slab = 0.1) {
  Slice s;
  s.axis_x = i;
  s.axis_y = j;
  s.through = std::move(through);
  s.slab_half_width = slab;
  return s;
}

// Points on an ellipse in the plane, as full n-D points of the slice plane.
std::vector<std::vector<double>> boundaryPoints(const PlaneEllipse& e, const Slice& s, int count) {
  std::vector<std::vector<double>> points;
  for (int k = 0; k < count; ++k) {
    const double t = 2 * M_PI * k / count;
    const double a = e.semi_major * std::cos(t), b = e.semi_minor * std::sin(t);
    std::vector<double> q = s.through;
    q[s.axis_x] = e.centre.x + a * std::cos(e.angle) - b * std::sin(e.angle);
    q[s.axis_y] = e.centre.y + a * std::sin(e.angle) + b * std::cos(e.angle);
    points.push_back(q);
  }
  return points;
}

TEST(Slice, CountsPointsWithinTheSlabAlongTheOtherAxes) {
  const Slice s = sliceOf(0, 2, {0.5, 0.5, 0.5, 0.5}, 0.1);
  EXPECT_DOUBLE_EQ(s.offPlane({9, 0.55, -3, 0.42}), 0.08);  // axes 0 and 2 do not count
  EXPECT_TRUE(s.onSlab({9, 0.55, -3, 0.42}));
  EXPECT_FALSE(s.onSlab({0.5, 0.5, 0.5, 0.61}));
  EXPECT_EQ(s.project({1, 2, 3, 4}).x, 1);
  EXPECT_EQ(s.project({1, 2, 3, 4}).y, 3);
  EXPECT_DOUBLE_EQ(sliceOf(0, 1, {0, 0}).offPlane({5, 7}), 0.0);  // R^2: everything is on it
}

TEST(Slice, RejectsBadAxesAndSlab) {
  EXPECT_THROW(checkSlice(sliceOf(1, 1, {0, 0, 0})), std::invalid_argument);
  EXPECT_THROW(checkSlice(sliceOf(0, 3, {0, 0, 0})), std::invalid_argument);
  EXPECT_THROW(checkSlice(sliceOf(0, 1, {0, 0}, -1)), std::invalid_argument);
  EXPECT_THROW(checkSlice(sliceOf(0, 1, {0, 0}, std::nan(""))), std::invalid_argument);
  EXPECT_NO_THROW(checkSlice(sliceOf(2, 0, {0, 0, 0})));
}

TEST(BoxSection, IsTheBoxOnTheSliceAxesWhenThePointIsInsideAlongTheOthers) {
  const std::vector<double> lo{0.1, 0.2, 0.3, 0.4}, hi{0.5, 0.6, 0.7, 0.8};
  const auto section = boxSection(lo, hi, sliceOf(1, 3, {0.3, 0, 0.5, 0}));
  ASSERT_TRUE(section);
  EXPECT_EQ(section->lower.x, 0.2);
  EXPECT_EQ(section->lower.y, 0.4);
  EXPECT_EQ(section->upper.x, 0.6);
  EXPECT_EQ(section->upper.y, 0.8);
  // Outside along axis 2, which the plane does not span: no section.
  EXPECT_FALSE(boxSection(lo, hi, sliceOf(1, 3, {0.3, 0, 0.71, 0})));
  // Boxes are closed: on a face counts.
  EXPECT_TRUE(boxSection(lo, hi, sliceOf(1, 3, {0.5, 0, 0.3, 0})));
  // Far away along a slice axis still gives the (whole) section.
  EXPECT_TRUE(boxSection(lo, hi, sliceOf(1, 3, {0.3, 42, 0.5, -42})));
}

TEST(EllipsoidSection, AxisModelThroughItsCentreHasSemiAxesRadiusTimesV) {
  trace::Ellipsoid record;
  record.model = "axis";
  record.v = {2.0, 0.5, 1.0};
  record.radius = 0.1;
  const Ellipsoid e = ellipsoidOf({0.3, 0.4, 0.5}, record);
  const auto xy = e.section(sliceOf(0, 1, {0.3, 0.4, 0.5}));
  ASSERT_TRUE(xy);
  EXPECT_NEAR(xy->semi_major, 0.2, 1e-12);
  EXPECT_NEAR(xy->semi_minor, 0.05, 1e-12);
  EXPECT_NEAR(std::sin(xy->angle), 0.0, 1e-12);  // major axis along x
  EXPECT_NEAR(xy->centre.x, 0.3, 1e-12);
  EXPECT_NEAR(xy->centre.y, 0.4, 1e-12);
  const auto yz = e.section(sliceOf(1, 2, {0.3, 0.4, 0.5}));
  ASSERT_TRUE(yz);
  EXPECT_NEAR(yz->semi_major, 0.1, 1e-12);
  EXPECT_NEAR(yz->semi_minor, 0.05, 1e-12);
  EXPECT_NEAR(std::abs(yz->angle), M_PI / 2, 1e-12);  // major axis along the plane's y (axis 2)
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(e.halfExtent(i), 0.1 * record.v[i], 1e-12);
}

TEST(EllipsoidSection, OffCentreSliceOfABallIsTheSmallerCircle) {
  const Ellipsoid ball = Ellipsoid::axisAligned({0, 0, 0}, {1, 1, 1});
  const auto s = ball.section(sliceOf(0, 1, {0.2, -0.1, 0.6}));
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->semi_major, 0.8, 1e-12);  // sqrt(1 - 0.6^2)
  EXPECT_NEAR(s->semi_minor, 0.8, 1e-12);
  EXPECT_NEAR(s->centre.x, 0.0, 1e-12);  // the centre projects, whatever `through` is in-plane
  EXPECT_NEAR(s->centre.y, 0.0, 1e-12);
  EXPECT_FALSE(ball.section(sliceOf(0, 1, {0, 0, 1.0})));  // only touches
  EXPECT_FALSE(ball.section(sliceOf(0, 1, {0, 0, 1.5})));
}

TEST(EllipsoidSection, OrientedSpheroidInThePlaneKeepsItsAxesAndAngle) {
  trace::Ellipsoid record;
  record.model = "oriented";
  record.axis_direction = {std::cos(0.5), std::sin(0.5)};
  record.along_scale = 3;
  record.across_scale = 1;
  record.radius = 0.05;
  const Ellipsoid e = ellipsoidOf({0.5, 0.5}, record);
  const auto s = e.section(sliceOf(0, 1, {0.5, 0.5}));
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->semi_major, 0.15, 1e-12);
  EXPECT_NEAR(s->semi_minor, 0.05, 1e-12);
  EXPECT_NEAR(s->angle, 0.5, 1e-12);
  // Bounding box half-widths of a rotated ellipse.
  EXPECT_NEAR(e.halfExtent(0), std::hypot(0.15 * std::cos(0.5), 0.05 * std::sin(0.5)), 1e-12);
  EXPECT_NEAR(e.halfExtent(1), std::hypot(0.15 * std::sin(0.5), 0.05 * std::cos(0.5)), 1e-12);
}

TEST(EllipsoidSection, OrientedSpheroidTiltedOutOfThePlaneShrinksAlongTheTilt) {
  // Axis u = (cos t, 0, sin t): in the (0, 1) plane the along-axis reach is
  // 1 / sqrt(cos^2 t / a^2 + sin^2 t / c^2) along x and c along y.
  const double t = 0.7, a = 2, c = 0.5;
  const Ellipsoid e = Ellipsoid::spheroid({0, 0, 0}, {std::cos(t), 0, std::sin(t)}, a, c);
  const auto s = e.section(sliceOf(0, 1, {0, 0, 0}));
  ASSERT_TRUE(s);
  const double reach_x = 1 / std::sqrt(std::pow(std::cos(t) / a, 2) + std::pow(std::sin(t) / c, 2));
  EXPECT_NEAR(std::max(s->semi_major, s->semi_minor), std::max(reach_x, c), 1e-12);
  EXPECT_NEAR(std::min(s->semi_major, s->semi_minor), std::min(reach_x, c), 1e-12);
}

// The n-D models' own definitions, written out independently of Ellipsoid's form.
double axisLevel(const std::vector<double>& x, const std::vector<double>& c,
                 const std::vector<double>& semi) {
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += std::pow((x[i] - c[i]) / semi[i], 2);
  return sum;
}

double spheroidLevel(const std::vector<double>& x, const std::vector<double>& c,
                     const std::vector<double>& unit, double along, double across) {
  double t = 0, all = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    t += (x[i] - c[i]) * unit[i];
    all += (x[i] - c[i]) * (x[i] - c[i]);
  }
  return t * t / (along * along) + (all - t * t) / (across * across);
}

TEST(EllipsoidSection, SixteenDimensionalSectionsLieOnTheSurface) {
  StableRng rng(16);
  const std::size_t n = 16;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> centre(n), semi(n), axis(n), through(n);
    double norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      centre[i] = rng.uniform(0, 1);
      semi[i] = rng.uniform(0.02, 0.5);
      axis[i] = rng.uniform(-1, 1);
      norm += axis[i] * axis[i];
    }
    for (double& a : axis) a /= std::sqrt(norm);
    const std::size_t i = trial % n, j = (trial * 7 + 3) % n;
    if (i == j) continue;
    // Through a point near the centre, so the plane cuts off-centre.
    for (std::size_t k = 0; k < n; ++k) through[k] = centre[k] + rng.uniform(-0.004, 0.004);
    const Slice s = sliceOf(i, j, through);

    const Ellipsoid box_like = Ellipsoid::axisAligned(centre, semi);
    const auto a = box_like.section(s);
    ASSERT_TRUE(a);
    for (const auto& q : boundaryPoints(*a, s, 24))
      EXPECT_NEAR(axisLevel(q, centre, semi), 1, 1e-9);

    const double along = rng.uniform(0.2, 0.6), across = rng.uniform(0.02, 0.1);
    const Ellipsoid spheroid = Ellipsoid::spheroid(centre, axis, along, across);
    const auto b = spheroid.section(s);
    ASSERT_TRUE(b);
    for (const auto& q : boundaryPoints(*b, s, 24)) {
      EXPECT_NEAR(spheroidLevel(q, centre, axis, along, across), 1, 1e-9);
    }
    EXPECT_GE(b->semi_major, b->semi_minor);
    for (std::size_t k = 0; k < n; ++k) {
      // (A^-1)_kk of a spheroid: c^2 + (a^2 - c^2) u_k^2.
      EXPECT_NEAR(
          spheroid.halfExtent(k),
          std::sqrt(across * across + (along * along - across * across) * axis[k] * axis[k]),
          1e-12);
    }
  }
}

TEST(InformedSet, SectionPointsHaveBestCostAsTheirSumOfFocalDistances) {
  const std::vector<double> start{0.1, 0.15, 0.5}, goal{0.9, 0.85, 0.5};
  const double best = 1.4;
  const auto set = informedSet(start, goal, best);
  ASSERT_TRUE(set);
  const Slice s = sliceOf(0, 1, {0.5, 0.5, 0.5});
  const auto section = set->section(s);
  ASSERT_TRUE(section);
  for (const auto& q : boundaryPoints(*section, s, 36)) {
    double to_start = 0, to_goal = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      to_start += std::pow(q[k] - start[k], 2);
      to_goal += std::pow(q[k] - goal[k], 2);
    }
    EXPECT_NEAR(std::sqrt(to_start) + std::sqrt(to_goal), best, 1e-9);
  }
  EXPECT_NEAR(section->semi_major, best / 2, 1e-12);
  EXPECT_FALSE(informedSet(start, goal, std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(informedSet(start, goal, 0.5));  // shorter than the straight line
}

TEST(EllipsoidOf, RejectsRecordsThatDescribeNoEllipsoid) {
  trace::Ellipsoid r;
  r.model = "axis";
  r.v = {1, 1};
  r.radius = 0.1;
  EXPECT_NO_THROW(ellipsoidOf({0, 0}, r));
  r.model = "sphere";
  EXPECT_THROW(ellipsoidOf({0, 0}, r), std::invalid_argument);
  r.model = "axis";
  EXPECT_THROW(ellipsoidOf({0, 0, 0}, r), std::invalid_argument);  // v too short
  r.v = {1, 0};
  EXPECT_THROW(ellipsoidOf({0, 0}, r), std::invalid_argument);
  r.v = {1, 1};
  r.radius = 0;
  EXPECT_THROW(ellipsoidOf({0, 0}, r), std::invalid_argument);
  r.radius = 0.1;
  r.model = "oriented";
  r.axis_direction = {0, 0};
  EXPECT_THROW(ellipsoidOf({0, 0}, r), std::invalid_argument);
}

// The planar arm's distance (`arm`) shapes no ellipsoid in the coordinates: figures leave it
// out rather than fail.
TEST(EllipsoidOf, TheArmsDistanceIsNoEllipsoidToDraw) {
  trace::Ellipsoid r;
  r.model = "arm";
  r.v = {1, 1};
  r.radius = 0.1;
  EXPECT_FALSE(drawsAsEllipsoid(r));
  EXPECT_THROW(ellipsoidOf({0, 0}, r), std::invalid_argument);
  r.model = "axis";
  EXPECT_TRUE(drawsAsEllipsoid(r));
  r.model = "oriented";
  EXPECT_TRUE(drawsAsEllipsoid(r));
}

TEST(DefaultAxes, AreTheTwoAlongWhichTheEllipsoidReachesFurthest) {
  const Ellipsoid e = Ellipsoid::axisAligned({0, 0, 0, 0, 0}, {0.1, 0.5, 0.2, 0.7, 0.1});
  EXPECT_EQ(defaultAxes(5, &e, nullptr), (std::pair<std::size_t, std::size_t>{1, 3}));
  // A ball ties everywhere: the force decides.
  const Ellipsoid ball = Ellipsoid::axisAligned({0, 0, 0, 0}, {1, 1, 1, 1});
  const std::vector<double> force{0.1, -0.9, 0.2, 0.5};
  EXPECT_EQ(defaultAxes(4, &ball, &force), (std::pair<std::size_t, std::size_t>{1, 3}));
  EXPECT_EQ(defaultAxes(4, &ball, nullptr), (std::pair<std::size_t, std::size_t>{0, 1}));
  EXPECT_EQ(defaultAxes(4, nullptr, &force), (std::pair<std::size_t, std::size_t>{1, 3}));
  EXPECT_EQ(defaultAxes(2, &ball, &force), (std::pair<std::size_t, std::size_t>{0, 1}));
}

TEST(Projection, InPlaneShareIsTheFractionOfLengthTheSliceShows) {
  const Slice s = sliceOf(0, 2, {0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(inPlaneShare({3, 12, 4, 0}, s), 5.0 / 13.0);
  EXPECT_DOUBLE_EQ(inPlaneShare({0, 1, 0, 0}, s), 0.0);
  EXPECT_DOUBLE_EQ(inPlaneShare({0, 0, 0, 0}, s), 0.0);
  EXPECT_DOUBLE_EQ(inPlaneShare({1, 0, 0, 0}, s), 1.0);
}

}  // namespace
}  // namespace fdit::viz
