#include "fdit/viz/common/palette.h"

#include <algorithm>
#include <cmath>

namespace fdit::viz {

std::uint32_t Rgba::hex() const {
  auto byte = [](double c) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
  };
  return (byte(r) << 16) | (byte(g) << 8) | byte(b);
}

Rgba mix(const Rgba& a, const Rgba& b, double t) {
  auto lerp = [t](double x, double y) { return (1 - t) * x + t * y; };
  return {lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), lerp(a.a, b.a)};
}

}  // namespace fdit::viz
