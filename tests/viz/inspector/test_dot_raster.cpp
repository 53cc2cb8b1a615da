// rasteriseDots, the inspector's sample dots as one picture: each dot is an anti-aliased disc
// of its colour where its placement puts it, later dots cover earlier ones, the alpha is
// straight (as ImGui blends), and a disc's coverage adds up to its area wherever it sits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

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

// The picture rasteriseDots makes, pixel by pixel in the plainest way: every dot over every
// pixel of its square, coverage from the distance of the pixel's centre to the disc's edge
// (the centre kept to a quarter pixel), blended premultiplied in bytes, each term rounded,
// then turned straight. The rasteriser skips and fills where it can; it must come out the same
// to the byte.
std::uint32_t div255(std::uint32_t x) {
  return (x + 128 + ((x + 128) >> 8)) >> 8;
}
std::uint8_t byteOf(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}
RgbaPicture plainDots(const std::vector<Dot>& dots, double radius, const DotPlacement& placement,
                      const PixelArea& area) {
  RgbaPicture p;
  p.width = area.width;
  p.height = area.height;
  p.rgba.assign(static_cast<std::size_t>(area.width * area.height * 4), 0);
  const double r = radius * placement.scale;
  const int half = static_cast<int>(std::ceil(r + 1));
  for (const Dot& d : dots) {
    const Vec2 at = (placement.offset + d.centre) * placement.scale;
    const long qx = std::lround(at.x * 4), qy = std::lround(at.y * 4);
    const long cx = qx >= 0 ? qx / 4 : -((-qx + 3) / 4), cy = qy >= 0 ? qy / 4 : -((-qy + 3) / 4);
    const double fx = static_cast<double>(qx - cx * 4) / 4,
                 fy = static_cast<double>(qy - cy * 4) / 4;
    const std::uint32_t c[3] = {byteOf(d.fill.r), byteOf(d.fill.g), byteOf(d.fill.b)};
    const std::uint32_t alpha = byteOf(d.fill.a);
    for (long y = cy - half; y <= cy + half; ++y) {
      for (long x = cx - half; x <= cx + half; ++x) {
        if (x < area.x0 || y < area.y0 || x >= area.x0 + area.width || y >= area.y0 + area.height)
          continue;
        const double dx = static_cast<double>(x - cx) + 0.5 - fx;
        const double dy = static_cast<double>(y - cy) + 0.5 - fy;
        const double cover = std::clamp(r + 0.5 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
        const std::uint32_t a =
            div255(static_cast<std::uint32_t>(std::lround(cover * 255)) * alpha);
        std::uint8_t* q =
            &p.rgba[static_cast<std::size_t>(((y - area.y0) * area.width + x - area.x0) * 4)];
        for (int k = 0; k < 4; ++k) {
          const std::uint32_t source = k < 3 ? div255(c[k] * a) : a;
          q[k] = static_cast<std::uint8_t>(
              std::min<std::uint32_t>(255, source + div255(q[k] * (255 - a))));
        }
      }
    }
  }
  for (std::size_t k = 0; k < p.rgba.size(); k += 4) {
    const std::uint32_t a = p.rgba[k + 3];
    if (a == 0 || a == 255) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      p.rgba[k + c] = static_cast<std::uint8_t>(
          std::min<std::uint32_t>(255, (p.rgba[k + c] * 255u + a / 2) / a));
    }
  }
  return p;
}

TEST(DotRaster, EveryPixelIsThePlainBlendOfTheDotsOverIt) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int round = 0; round < 60; ++round) {
    // Opaque dots (as the inspector's samples are) in most rounds, translucent ones in some;
    // many overlapping, some past the area's edges; radii from under a pixel to several.
    const bool translucent = round % 4 == 3;
    const double radius = 0.3 + 6 * unit(random);
    const DotPlacement placement{{unit(random) * 5 - 2, unit(random) * 5 - 2},
                                 round % 3 == 0 ? 1.0 : 0.5 + 2 * unit(random)};
    const PixelArea area{static_cast<int>(unit(random) * 10) - 5,
                         static_cast<int>(unit(random) * 10) - 5, 30 + round, 25 + round / 2};
    std::vector<Dot> dots(200 + static_cast<std::size_t>(round) * 20);
    for (Dot& d : dots) {
      d.centre = {unit(random) * (area.width + 20) / placement.scale - 10,
                  unit(random) * (area.height + 20) / placement.scale - 10};
      const double a = translucent ? unit(random) : 1.0;
      d.fill = {unit(random), unit(random), unit(random), a};
    }
    const RgbaPicture got = rasteriseDots(dots, radius, placement, area);
    const RgbaPicture want = plainDots(dots, radius, placement, area);
    ASSERT_EQ(got.rgba.size(), want.rgba.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < got.rgba.size(); ++i) differ += got.rgba[i] != want.rgba[i] ? 1 : 0;
    EXPECT_EQ(differ, 0u) << "round " << round << ", radius " << radius;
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
