#include "palette.h"

#include <algorithm>
#include <cmath>

namespace fdit::viz {

std::uint32_t Rgba::hex() const {
  auto byte = [](double c) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
  };
  return (byte(r) << 16) | (byte(g) << 8) | byte(b);
}

}  // namespace fdit::viz
