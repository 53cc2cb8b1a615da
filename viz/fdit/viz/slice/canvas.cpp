#include "fdit/viz/slice/canvas.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fdit::viz {

std::vector<Vec2> arrowOutline(Vec2 tail, Vec2 tip, const ArrowStyle& style) {
  const Vec2 along = tip - tail;
  const double length = along.length();
  if (length <= 0) return {};
  const Vec2 unit = along * (1 / length);
  const Vec2 side = unit.perpendicular();
  const double head_length = std::min(style.head_length, 0.6 * length);
  // Shrink the head's width with its length so its shape stays the same.
  const double head_half = 0.5 * style.head_width * head_length / style.head_length;
  const double shaft_half = 0.5 * std::min(style.shaft_width, style.head_width);
  const Vec2 neck = tip - unit * head_length;
  return {tail + side * shaft_half, neck + side * shaft_half, neck + side * head_half, tip,
          neck - side * head_half,  neck - side * shaft_half, tail - side * shaft_half};
}

void Canvas::dots(const std::vector<Dot>& dots, double radius) {
  for (const Dot& d : dots) circle(d.centre, radius, Style::filled(d.fill));
}

void checkPageSize(PageSize page) {
  if (!(page.width >= 1) || !(page.height >= 1) || page.width > 1e5 || page.height > 1e5) {
    throw std::invalid_argument("page size must be between 1 and 100000 px, got " +
                                std::to_string(page.width) + " x " + std::to_string(page.height));
  }
}

}  // namespace fdit::viz
