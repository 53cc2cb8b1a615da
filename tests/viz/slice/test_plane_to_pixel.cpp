// The world-to-pixel transform, tick choice, arrow scaling and the shared arrow outline.

#include <gtest/gtest.h>

#include <cmath>

#include "fdit/viz/slice/arrow_scale.h"
#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/plane_to_pixel.h"

namespace fdit::viz {
namespace {

TEST(PlaneToPixel, MapsTheWindowOntoThePlotWithYUp) {
  const PlaneToPixel t({{0, 0}, {1, 1}}, {100, 50, 400, 400});
  const Vec2 lower_left = t({0, 0}), upper_right = t({1, 1});
  EXPECT_DOUBLE_EQ(lower_left.x, 100);
  EXPECT_DOUBLE_EQ(lower_left.y, 450);
  EXPECT_DOUBLE_EQ(upper_right.x, 500);
  EXPECT_DOUBLE_EQ(upper_right.y, 50);
  EXPECT_DOUBLE_EQ(t.pixelsPerUnit(), 400);
  const Vec2 back = t.toPlane(t({0.25, 0.75}));
  EXPECT_NEAR(back.x, 0.25, 1e-12);
  EXPECT_NEAR(back.y, 0.75, 1e-12);
}

TEST(PlaneToPixel, KeepsOneScaleAndCentresAWindowOfAnotherShape) {
  // A 2:1 window in a square area: 300 px wide, 150 px tall, centred vertically.
  const PlaneToPixel t({{-1, 0}, {1, 1}}, {0, 0, 300, 300});
  EXPECT_DOUBLE_EQ(t.pixelsPerUnit(), 150);
  EXPECT_DOUBLE_EQ(t.plot().x, 0);
  EXPECT_DOUBLE_EQ(t.plot().y, 75);
  EXPECT_DOUBLE_EQ(t.plot().width, 300);
  EXPECT_DOUBLE_EQ(t.plot().height, 150);
  EXPECT_DOUBLE_EQ(t({0, 0.5}).x, 150);
  EXPECT_DOUBLE_EQ(t({0, 0.5}).y, 150);
}

TEST(PlaneToPixel, RejectsEmptyWindowsAndAreas) {
  EXPECT_THROW(PlaneToPixel({{0, 0}, {0, 1}}, {0, 0, 10, 10}), std::invalid_argument);
  EXPECT_THROW(PlaneToPixel({{0, 0}, {1, 1}}, {0, 0, 0, 10}), std::invalid_argument);
}

TEST(Ticks, AreRoundStepsInsideTheRange) {
  const auto ticks = niceTicks(0, 1, 5);
  ASSERT_EQ(ticks.size(), 6u);
  EXPECT_DOUBLE_EQ(ticks.front(), 0);
  EXPECT_NEAR(ticks[1], 0.2, 1e-12);
  EXPECT_NEAR(ticks.back(), 1.0, 1e-12);
  const auto zoomed = niceTicks(0.213, 0.417, 5);
  for (double t : zoomed) {
    EXPECT_GE(t, 0.213);
    EXPECT_LE(t, 0.417);
  }
  EXPECT_NEAR(zoomed[1] - zoomed[0], 0.05, 1e-12);
  EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(tickLabel(0.3, 0.05), "0.30");
  EXPECT_EQ(tickLabel(2, 1), "2");
  EXPECT_EQ(tickLabel(niceTicks(-0.1, 0.1, 4)[2], 0.05), "0.00");  // no "-0.00"
}

TEST(ArrowScale, NormalisedIsLinearInTheMagnitude) {
  const ArrowScale s(ArrowScaling::kNormalised, {0.5, 2, 1});
  EXPECT_DOUBLE_EQ(s.fraction(2), 1);
  EXPECT_DOUBLE_EQ(s.fraction(0.5), 0.25);
  EXPECT_DOUBLE_EQ(s.fraction(0), 0);
  EXPECT_NE(s.describe().find("|F|"), std::string::npos);
}

TEST(ArrowScale, LogarithmicKeepsEveryDecadeVisible) {
  const ArrowScale s(ArrowScaling::kLogarithmic, {1e-6, 1e-2, 1}, 3);
  EXPECT_DOUBLE_EQ(s.fraction(1), 1);
  EXPECT_NEAR(s.fraction(0.1), ArrowScale::kLogFloor + (1 - ArrowScale::kLogFloor) * 2 / 3, 1e-12);
  EXPECT_NEAR(s.fraction(1e-3), ArrowScale::kLogFloor, 1e-12);
  EXPECT_NEAR(s.fraction(1e-6), ArrowScale::kLogFloor, 1e-12);  // below the range: the floor
  EXPECT_GT(s.fraction(0.01), s.fraction(0.001));
  EXPECT_EQ(s.fraction(0), 0);
  EXPECT_NE(s.describe().find("3 decades"), std::string::npos);
  EXPECT_NE(s.describe().find("log"), std::string::npos);
  EXPECT_THROW(ArrowScale(ArrowScaling::kLogarithmic, {-1}), std::invalid_argument);
}

TEST(ArrowScale, SpansTheDecadesOfTheContributions) {
  EXPECT_DOUBLE_EQ(ArrowScale::decadesSpanned({1, 0.5, 0.2}), 1);
  EXPECT_DOUBLE_EQ(ArrowScale::decadesSpanned({1, 1e-3}), 3);
  EXPECT_DOUBLE_EQ(ArrowScale::decadesSpanned({2e-6, 1, 0, 0.3}), 6);  // zero ignored
  EXPECT_DOUBLE_EQ(ArrowScale::decadesSpanned({}), 1);
  EXPECT_EQ(ArrowScale(ArrowScaling::kLogarithmic, {1}, 1).describe().find("decades"),
            std::string::npos);  // "1 decade"
}

TEST(ArrowOutline, EndsAtTheTipAndIsSymmetric) {
  const ArrowStyle style{{0, 0, 0}, 2, 10, 8};
  const auto outline = arrowOutline({0, 0}, {100, 0}, style);
  ASSERT_EQ(outline.size(), 7u);
  EXPECT_DOUBLE_EQ(outline[3].x, 100);
  EXPECT_DOUBLE_EQ(outline[3].y, 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(outline[k].x, outline[6 - k].x);
    EXPECT_DOUBLE_EQ(outline[k].y, -outline[6 - k].y);
  }
  EXPECT_DOUBLE_EQ(outline[2].x, 90);  // head length
  EXPECT_DOUBLE_EQ(std::abs(outline[2].y), 4);
  // A short arrow keeps its head within 60 % of its length.
  const auto short_one = arrowOutline({0, 0}, {0, 10}, style);
  EXPECT_DOUBLE_EQ(short_one[2].y, 4);
  EXPECT_TRUE(arrowOutline({3, 3}, {3, 3}, style).empty());
}

}  // namespace
}  // namespace fdit::viz
