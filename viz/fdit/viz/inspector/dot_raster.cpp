#include "fdit/viz/inspector/dot_raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "fdit/common/populate_pages.h"

namespace fdit::viz {
namespace {

// Positions are kept to 1/kPhases px: a pre-made coverage mask for each sub-pixel offset turns
// a disc into a copy loop, with no square root per pixel.
constexpr int kPhases = 4;
constexpr int kMaxSide = 16384;

// Coverage (0-255) of a disc of the layer's radius whose centre lies `phase_x / kPhases`,
// `phase_y / kPhases` px right of and below the corner of its centre pixel, over the
// (2 * half + 1)^2 pixels around that pixel. Each row also says where its coverage is not zero
// and where it is whole, so that a dot's pixels outside the disc cost nothing and those inside
// it are a plain fill; only the ring at its edge is blended.
struct Mask {
  int half = 0;
  std::vector<std::uint8_t> coverage;  // rows top down
  struct Row {
    int begin = 0, end = 0;            // the columns with coverage above 0
    int full_begin = 0, full_end = 0;  // inside those, the columns all at 255 (may be empty)
  };
  std::vector<Row> rows;
};

Mask makeMask(double radius, int phase_x, int phase_y) {
  Mask m;
  m.half = static_cast<int>(std::ceil(radius + 1));
  const int side = 2 * m.half + 1;
  m.coverage.resize(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  m.rows.resize(static_cast<std::size_t>(side));
  const double cx = static_cast<double>(phase_x) / kPhases,
               cy = static_cast<double>(phase_y) / kPhases;
  for (int j = 0; j < side; ++j) {
    const std::uint8_t* row = &m.coverage[static_cast<std::size_t>(j * side)];
    for (int i = 0; i < side; ++i) {
      // Pixel centres sit at half-integers; the centre pixel's corner is at (half, half).
      const double dx = i - m.half + 0.5 - cx, dy = j - m.half + 0.5 - cy;
      const double c = std::clamp(radius + 0.5 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
      m.coverage[static_cast<std::size_t>(j * side + i)] =
          static_cast<std::uint8_t>(std::lround(c * 255));
    }
    // A disc's coverage along a row rises and then falls, so both sets are runs; the checks
    // below keep the spans honest should rounding ever break that (a run that is not whole
    // throughout is left to the blending path, which handles any coverage).
    Mask::Row& r = m.rows[static_cast<std::size_t>(j)];
    r.begin = side;
    r.end = 0;
    for (int i = 0; i < side; ++i) {
      if (row[i] == 0) continue;
      r.begin = std::min(r.begin, i);
      r.end = i + 1;
    }
    if (r.begin >= r.end) r.begin = r.end = 0;
    r.full_begin = r.full_end = r.begin;
    const std::uint8_t* first = std::find(row + r.begin, row + r.end, 255);
    if (first != row + r.end) {
      const std::uint8_t* past =
          std::find_if(first, row + r.end, [](std::uint8_t c) { return c != 255; });
      if (std::find(past, row + r.end, 255) == row + r.end) {
        r.full_begin = static_cast<int>(first - row);
        r.full_end = static_cast<int>(past - row);
      }
    }
  }
  return m;
}

// x / 255, rounded, for x in 0 .. 255 * 255.
inline std::uint32_t div255(std::uint32_t x) {
  x += 128;
  return (x + (x >> 8)) >> 8;
}

// A pixel's four bytes as the four 16-bit lanes of a word, so that "over" blends all four
// channels with two multiplications: each lane holds a byte times a byte (at most 255 * 255)
// and the steps of div255 never carry from one lane into the next.
constexpr std::uint64_t kLowBytes = 0x00ff00ff00ff00ffull;

inline std::uint64_t spread(const std::uint8_t* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, 4);
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000ffff0000ffffull;
  return (x | (x << 8)) & kLowBytes;
}

inline void gather(std::uint64_t x, std::uint8_t* p) {
  x = (x | (x >> 8)) & 0x0000ffff0000ffffull;
  const auto v = static_cast<std::uint32_t>(x | (x >> 16));
  std::memcpy(p, &v, 4);
}

// div255 in each lane.
inline std::uint64_t div255Lanes(std::uint64_t x) {
  x += 0x0080008000800080ull;
  return ((x + ((x >> 8) & kLowBytes)) >> 8) & kLowBytes;
}

// min(255, lane) in each lane, for lanes of at most 510.
inline std::uint64_t cap255Lanes(std::uint64_t x) {
  const std::uint64_t over = x & 0x0100010001000100ull;
  return (x | (over - (over >> 8))) & kLowBytes;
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
  const std::size_t bytes =
      static_cast<std::size_t>(area.width) * static_cast<std::size_t>(area.height) * 4;
  picture.rgba.reserve(bytes);
  populateRoom(picture.rgba, bytes);  // one call, not a page fault every 4 KiB
  picture.rgba.assign(bytes, 0);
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
    const std::uint8_t solid[4] = {static_cast<std::uint8_t>(red), static_cast<std::uint8_t>(green),
                                   static_cast<std::uint8_t>(blue), 255};
    const std::uint64_t colour_lanes = spread(solid);
    // Blends coverage `cover` of the dot over pixel `p`: per channel, premultiplied,
    // min(255, div255(colour * a) + div255(below * (255 - a))), each term rounded (so a sum
    // can reach 256, hence the cap), the alpha channel's colour being 255.
    auto blend = [&](std::uint8_t cover, std::uint8_t* p) {
      const std::uint32_t a = div255(cover * alpha);
      if (a == 0) return;
      if (a == 255) {
        std::memcpy(p, solid, 4);
        return;
      }
      const std::uint64_t source = div255Lanes(colour_lanes * a);
      const std::uint64_t below = div255Lanes(spread(p) * (255 - a));
      gather(cap255Lanes(source + below), p);
    };
    for (int j = j0; j < j1; ++j) {
      const Mask::Row& span = mask.rows[static_cast<std::size_t>(j)];
      const std::uint8_t* cover = &mask.coverage[static_cast<std::size_t>(j * side)];
      std::uint8_t* row = &picture.rgba[static_cast<std::size_t>(cy - half + j - area.y0) * stride];
      // Column i of the mask is this pixel of the row (i0 .. i1 - 1 lie inside the area).
      auto pixel = [&](int i) {
        return row + static_cast<std::size_t>(cx - half + i - area.x0) * 4;
      };
      const int from = std::max(i0, span.begin), to = std::min(i1, span.end);
      if (from >= to) continue;
      // Whole coverage of an opaque dot is its colour, whatever was below.
      int fill_from = to, fill_to = to;
      if (alpha == 255) {
        fill_from = std::clamp(span.full_begin, from, to);
        fill_to = std::clamp(span.full_end, fill_from, to);
      }
      for (int i = from; i < fill_from; ++i) blend(cover[i], pixel(i));
      for (int i = fill_from; i < fill_to; ++i) std::memcpy(pixel(i), solid, 4);
      for (int i = fill_to; i < to; ++i) blend(cover[i], pixel(i));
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
