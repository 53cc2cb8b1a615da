#include "fdit/viz/inspector/dot_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fdit::viz {
namespace {

// Positions are kept to 1/kPhases px: a pre-made coverage mask for each sub-pixel offset turns
// a disc into a copy loop, with no square root per pixel.
constexpr int kPhases = 4;
constexpr int kMaxSide = 16384;

// Coverage (0-255) of a disc of the layer's radius whose centre lies `phase_x / kPhases`,
// `phase_y / kPhases` px right of and below the corner of its centre pixel, over the
// (2 * half + 1)^2 pixels around that pixel.
struct Mask {
  int half = 0;
  std::vector<std::uint8_t> coverage;  // rows top down
};

Mask makeMask(double radius, int phase_x, int phase_y) {
  Mask m;
  m.half = static_cast<int>(std::ceil(radius + 1));
  const int side = 2 * m.half + 1;
  m.coverage.resize(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  const double cx = static_cast<double>(phase_x) / kPhases,
               cy = static_cast<double>(phase_y) / kPhases;
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      // Pixel centres sit at half-integers; the centre pixel's corner is at (half, half).
      const double dx = i - m.half + 0.5 - cx, dy = j - m.half + 0.5 - cy;
      const double c = std::clamp(radius + 0.5 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
      m.coverage[static_cast<std::size_t>(j * side + i)] =
          static_cast<std::uint8_t>(std::lround(c * 255));
    }
  }
  return m;
}

// x / 255, rounded, for x in 0 .. 255 * 255.
inline std::uint32_t div255(std::uint32_t x) {
  x += 128;
  return (x + (x >> 8)) >> 8;
}

std::uint8_t byteOf(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
}

// The dot's centre pixel (floor of its position in kPhases-ths) and its phase there.
void locate(double device, int& pixel, int& phase) {
  const long quarters = std::lround(device * kPhases);
  const long p = quarters >= 0 ? quarters / kPhases : -((-quarters + kPhases - 1) / kPhases);
  pixel = static_cast<int>(p);
  phase = static_cast<int>(quarters - p * kPhases);
}

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

}  // namespace

PixelArea intersect(const PixelArea& a, const PixelArea& b) {
  const int x0 = std::max(a.x0, b.x0), y0 = std::max(a.y0, b.y0);
  const int x1 = std::min(a.x0 + a.width, b.x0 + b.width);
  const int y1 = std::min(a.y0 + a.height, b.y0 + b.height);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

PixelArea dotsBounds(const std::vector<Dot>& dots, double radius, const DotPlacement& placement) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Dot& d : dots) {
    const Vec2 at = (placement.offset + d.centre) * placement.scale;
    if (!finite(at)) continue;
    x0 = std::min(x0, at.x);
    y0 = std::min(y0, at.y);
    x1 = std::max(x1, at.x);
    y1 = std::max(y1, at.y);
  }
  if (!(x0 <= x1)) return {};
  const double reach = radius * placement.scale + 1;
  auto clampInt = [](double v) { return static_cast<int>(std::clamp(v, -1e9, 1e9)); };
  const int ix0 = clampInt(std::floor(x0 - reach)), iy0 = clampInt(std::floor(y0 - reach));
  const int ix1 = clampInt(std::ceil(x1 + reach)), iy1 = clampInt(std::ceil(y1 + reach));
  return {ix0, iy0, ix1 - ix0, iy1 - iy0};
}

RgbaPicture rasteriseDots(const std::vector<Dot>& dots, double radius,
                          const DotPlacement& placement, const PixelArea& area) {
  if (area.width < 0 || area.height < 0 || area.width > kMaxSide || area.height > kMaxSide) {
    throw std::invalid_argument("a dot layer of " + std::to_string(area.width) + " x " +
                                std::to_string(area.height) + " px is out of range (0 to " +
                                std::to_string(kMaxSide) + " a side)");
  }
  const double r = radius * placement.scale;
  if (!(r > 0) || !std::isfinite(r) || r > kMaxSide) {
    throw std::invalid_argument("a dot's radius must be positive and finite");
  }
  RgbaPicture picture;
  picture.width = area.width;
  picture.height = area.height;
  picture.rgba.assign(
      static_cast<std::size_t>(area.width) * static_cast<std::size_t>(area.height) * 4, 0);
  if (area.width == 0 || area.height == 0) return picture;

  std::array<Mask, kPhases * kPhases> masks;
  for (int py = 0; py < kPhases; ++py) {
    for (int px = 0; px < kPhases; ++px)
      masks[static_cast<std::size_t>(py * kPhases + px)] = makeMask(r, px, py);
  }
  const int half = masks[0].half, side = 2 * half + 1;
  const std::size_t stride = static_cast<std::size_t>(area.width) * 4;
  // Blended premultiplied (so "over" is a multiply-add), turned straight at the end.
  for (const Dot& d : dots) {
    const Vec2 at = (placement.offset + d.centre) * placement.scale;
    if (!finite(at)) continue;
    int cx = 0, cy = 0, phase_x = 0, phase_y = 0;
    locate(at.x, cx, phase_x);
    locate(at.y, cy, phase_y);
    const int i0 = std::max(0, area.x0 - (cx - half)), j0 = std::max(0, area.y0 - (cy - half));
    const int i1 = std::min(side, area.x0 + area.width - (cx - half));
    const int j1 = std::min(side, area.y0 + area.height - (cy - half));
    if (i0 >= i1 || j0 >= j1) continue;
    const Mask& mask = masks[static_cast<std::size_t>(phase_y * kPhases + phase_x)];
    const std::uint32_t red = byteOf(d.fill.r), green = byteOf(d.fill.g), blue = byteOf(d.fill.b);
    const std::uint32_t alpha = byteOf(d.fill.a);
    for (int j = j0; j < j1; ++j) {
      const std::uint8_t* cover = &mask.coverage[static_cast<std::size_t>(j * side)];
      std::uint8_t* row = &picture.rgba[static_cast<std::size_t>(cy - half + j - area.y0) * stride];
      for (int i = i0; i < i1; ++i) {
        const std::uint32_t a = div255(cover[i] * alpha);
        if (a == 0) continue;
        std::uint8_t* p = row + static_cast<std::size_t>(cx - half + i - area.x0) * 4;
        if (a == 255) {
          p[0] = static_cast<std::uint8_t>(red);
          p[1] = static_cast<std::uint8_t>(green);
          p[2] = static_cast<std::uint8_t>(blue);
          p[3] = 255;
          continue;
        }
        const std::uint32_t keep = 255 - a;
        // Each term rounds, so a sum can reach 256: cap it.
        auto over = [keep](std::uint32_t source, std::uint8_t below) {
          return static_cast<std::uint8_t>(
              std::min<std::uint32_t>(255, source + div255(below * keep)));
        };
        p[0] = over(div255(red * a), p[0]);
        p[1] = over(div255(green * a), p[1]);
        p[2] = over(div255(blue * a), p[2]);
        p[3] = over(a, p[3]);
      }
    }
  }
  for (std::size_t k = 0; k < picture.rgba.size(); k += 4) {
    std::uint8_t* p = &picture.rgba[k];
    const std::uint32_t a = p[3];
    if (a == 0 || a == 255) continue;
    for (int c = 0; c < 3; ++c) {
      p[c] = static_cast<std::uint8_t>(std::min<std::uint32_t>(255, (p[c] * 255u + a / 2) / a));
    }
  }
  return picture;
}

}  // namespace fdit::viz
