#pragma once

// A layer of many small discs rasterised on the CPU into one RGBA picture. The inspector shows
// a run's tens of thousands of sample dots this way: as ImGui shapes they are millions of
// anti-aliased triangles a frame (0.4 s a frame on OSMesa's rasteriser for 72,766 samples), as
// one picture a single textured rectangle, redrawn only when the dots change.

#include <cstdint>
#include <vector>

#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {

// A rectangle of device pixels: columns x0 .. x0 + width - 1, rows y0 .. y0 + height - 1.
struct PixelArea {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  bool operator==(const PixelArea& o) const {
    return x0 == o.x0 && y0 == o.y0 && width == o.width && height == o.height;
  }
};

// Rows top down, 4 bytes a pixel, straight (not premultiplied) alpha, as ImGui blends.
struct RgbaPicture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// Where the dots land: a dot's device position is (offset + centre) * scale and its radius
// radius * scale, so page px can be drawn on a screen of any origin and pixel density.
struct DotPlacement {
  Vec2 offset;
  double scale = 1;
};

// The dots drawn in order over a transparent `area`, each an anti-aliased disc (coverage from
// the distance of a pixel's centre to the disc's edge, its centre kept to a quarter pixel).
// Dots that miss the area leave no mark. std::invalid_argument for an area larger than
// 16384 px a side or a radius that is not positive.
RgbaPicture rasteriseDots(const std::vector<Dot>& dots, double radius,
                          const DotPlacement& placement, const PixelArea& area);

// The smallest area that holds every dot of the layer (empty when there are none).
PixelArea dotsBounds(const std::vector<Dot>& dots, double radius, const DotPlacement& placement);

// The overlap of two areas (zero width or height when they do not overlap).
PixelArea intersect(const PixelArea& a, const PixelArea& b);

}  // namespace fdit::viz
