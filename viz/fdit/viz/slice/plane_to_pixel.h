#pragma once

#include <string>
#include <vector>

#include "fdit/viz/slice/slice_geometry.h"
#include "fdit/viz/slice/vec2.h"

namespace fdit::viz {

// Maps the slice plane (world units, y up) to canvas pixels (y down) at one scale on both
// axes, so circles stay circles and angles stay true. The window is fitted into the area
// given, centred; `plot()` is the part of the area the window fills.
class PlaneToPixel {
 public:
  // The unit square onto a 1 px square, until assigned.
  PlaneToPixel() = default;
  // Throws std::invalid_argument for an empty window or area.
  PlaneToPixel(const PlaneBox& window, const Rect& area);

  Vec2 operator()(Vec2 plane) const;
  Vec2 toPlane(Vec2 pixel) const;
  double pixelsPerUnit() const { return scale_; }
  const PlaneBox& window() const { return window_; }
  const Rect& plot() const { return plot_; }

 private:
  PlaneBox window_{{0, 0}, {1, 1}};
  Rect plot_{0, 0, 1, 1};
  double scale_ = 1;
};

// Round tick positions (steps of 1, 2 or 5 times a power of ten) covering [lo, hi], about
// `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target);
// `value` with as many decimals as the tick step needs ("0.25", "1", "-0.5").
std::string tickLabel(double value, double step);

}  // namespace fdit::viz
