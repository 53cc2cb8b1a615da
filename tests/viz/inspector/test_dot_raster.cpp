// rasteriseDots, the inspector's sample dots as one picture: each dot is an anti-aliased disc
// of its colour where its placement puts it, later dots cover earlier ones, the alpha is
// straight (as ImGui blends), and a disc's coverage adds up to its area wherever it sits.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "fdit/viz/inspector/dot_raster.h"

namespace fdit::viz {
namespace {

const Rgba kRed{1, 0, 0}, kBlue{0, 0, 1};

struct Pixel {
  int r, g, b, a;
};
Pixel at(const RgbaPicture& p, int x, int y) {
  const std::uint8_t* q = &p.rgba[static_cast<std::size_t>((y * p.width + x) * 4)];
  return {q[0], q[1], q[2], q[3]};
}

TEST(DotRaster, ADotIsItsColourInsideTransparentOutsideAndShadedAtItsEdge) {
  // Centred half a pixel right of a pixel corner: its edge on the x axis crosses pixel 25's
  // centre.
  const RgbaPicture p = rasteriseDots({{{20.5, 20}, kRed}}, 5, {}, {0, 0, 40, 40});
  ASSERT_EQ(p.width, 40);
  ASSERT_EQ(p.rgba.size(), 40u * 40 * 4);
  const Pixel centre = at(p, 20, 20);
  EXPECT_EQ(centre.r, 255);
  EXPECT_EQ(centre.b, 0);
  EXPECT_EQ(centre.a, 255);
  EXPECT_EQ(at(p, 27, 20).a, 0);  // 7.5 px from the centre
  EXPECT_EQ(at(p, 20, 12).a, 0);
  const Pixel edge = at(p, 25, 20);  // about half covered
  EXPECT_GT(edge.a, 64);
  EXPECT_LT(edge.a, 192);
  EXPECT_EQ(edge.r, 255) << "straight alpha keeps the colour whole";
}

TEST(DotRaster, ALaterDotCoversAnEarlierOneAndATranslucentOneBlends) {
  const RgbaPicture p = rasteriseDots(
      {{{10, 10}, kRed}, {{14, 10}, kBlue}, {{30, 10}, kRed}, {{30, 10}, {0, 0, 1, 0.5}}}, 4, {},
      {0, 0, 40, 20});
  const Pixel over = at(p, 12, 10);
  EXPECT_EQ(over.b, 255);
  EXPECT_EQ(over.r, 0);
  const Pixel mixed = at(p, 30, 10);
  EXPECT_EQ(mixed.a, 255);
  EXPECT_NEAR(mixed.r, 128, 2);
  EXPECT_NEAR(mixed.b, 128, 2);
}

TEST(DotRaster, PlacementShiftsAndScalesAndTheAreaCutsOut) {
  // Page point (10, 10) on a screen 100 px right and 50 down, at 2 device px a unit.
  const DotPlacement placement{{100, 50}, 2};
  const RgbaPicture p =
      rasteriseDots({{{10, 10}, kRed}, {{500, 500}, kBlue}}, 3, placement, {200, 100, 40, 40});
  EXPECT_EQ(at(p, 20, 20).a, 255);  // device (220, 120)
  EXPECT_EQ(at(p, 24, 20).a, 255);  // 4.5 px out: inside a radius of 6 device px
  EXPECT_EQ(at(p, 28, 20).a, 0);
  for (std::size_t i = 2; i < p.rgba.size(); i += 4) EXPECT_EQ(p.rgba[i], 0) << "no blue";
  const PixelArea bounds = dotsBounds({{{10, 10}, kRed}}, 3, placement);
  EXPECT_EQ(bounds.x0, 213);
  EXPECT_EQ(bounds.width, 14);
  EXPECT_EQ(intersect(bounds, {0, 0, 215, 1000}).width, 2);
  EXPECT_EQ(intersect(bounds, {300, 0, 10, 10}).width, 0);
}

TEST(DotRaster, ADiscsCoverageAddsUpToItsAreaWhereverItSits) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(0, 1), size(1, 9);
  for (int k = 0; k < 200; ++k) {
    const double r = size(random);
    const RgbaPicture p =
        rasteriseDots({{{20 + offset(random), 20 + offset(random)}, kRed}}, r, {}, {0, 0, 41, 41});
    double covered = 0;
    for (std::size_t i = 3; i < p.rgba.size(); i += 4) covered += p.rgba[i] / 255.0;
    EXPECT_NEAR(covered, M_PI * r * r, 0.02 * M_PI * r * r + 1.5) << "radius " << r;
  }
}

TEST(DotRaster, AnAreaOutOfRangeOrABadRadiusIsRefused) {
  EXPECT_THROW(rasteriseDots({}, 3, {}, {0, 0, 20000, 10}), std::invalid_argument);
  EXPECT_THROW(rasteriseDots({}, 0, {}, {0, 0, 10, 10}), std::invalid_argument);
  EXPECT_THROW(rasteriseDots({}, std::nan(""), {}, {0, 0, 10, 10}), std::invalid_argument);
  EXPECT_EQ(rasteriseDots({{{5, 5}, kRed}}, 3, {}, {0, 0, 0, 0}).rgba.size(), 0u);
}

}  // namespace
}  // namespace fdit::viz
