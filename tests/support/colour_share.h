#pragma once

// What share of a region's pixels have (within a few levels) one colour: how the inspector's
// tests tell a panel's background from the text and widgets on it, whatever the image type.

#include <cstddef>

#include "fdit/viz/slice/vec2.h"
#include "support/png_pixels.h"

namespace fdit::viz::test {

// `at(x, y)` gives the colour of pixel (x, y).
template <class At>
double colourShare(const Rect& region, const Rgba& colour, At at) {
  std::size_t n = 0, same = 0;
  for (int y = static_cast<int>(region.y); y < static_cast<int>(region.bottom()); ++y) {
    for (int x = static_cast<int>(region.x); x < static_cast<int>(region.right()); ++x) {
      ++n;
      same += near(at(x, y), colour, 3.0 / 255) ? 1 : 0;
    }
  }
  return n == 0 ? 0 : static_cast<double>(same) / static_cast<double>(n);
}

}  // namespace fdit::viz::test
