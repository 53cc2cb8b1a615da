#include "fdit/viz/slice/plane_to_pixel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fdit::viz {

PlaneToPixel::PlaneToPixel(const PlaneBox& window, const Rect& area) : window_(window) {
  const double w = window.upper.x - window.lower.x;
  const double h = window.upper.y - window.lower.y;
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h)) {
    throw std::invalid_argument("the plot window must have a positive, finite width and height");
  }
  if (!(area.width > 0) || !(area.height > 0)) {
    throw std::invalid_argument("the plot area must have a positive width and height");
  }
  scale_ = std::min(area.width / w, area.height / h);
  plot_.width = w * scale_;
  plot_.height = h * scale_;
  plot_.x = area.x + (area.width - plot_.width) / 2;
  plot_.y = area.y + (area.height - plot_.height) / 2;
}

Vec2 PlaneToPixel::operator()(Vec2 plane) const {
  return {plot_.x + (plane.x - window_.lower.x) * scale_,
          plot_.bottom() - (plane.y - window_.lower.y) * scale_};
}

Vec2 PlaneToPixel::toPlane(Vec2 pixel) const {
  return {window_.lower.x + (pixel.x - plot_.x) / scale_,
          window_.lower.y + (plot_.bottom() - pixel.y) / scale_};
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo) || target < 1) return {};
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0;; ++i) {
    const double t = first + i * step;
    if (t > hi + 1e-9 * step) break;
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string tickLabel(double value, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 9);
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace fdit::viz
