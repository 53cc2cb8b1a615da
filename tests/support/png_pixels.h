#pragma once

// Reads a PNG file back (Cairo's PNG loader) to look at its pixels.

#include <cstdint>
#include <string>
#include <vector>

#include "fdit/viz/common/palette.h"
#include "fdit/viz/slice/vec2.h"

namespace fdit::viz::test {

class PngPixels {
 public:
  explicit PngPixels(const std::string& path);  // throws std::runtime_error if unreadable

  int width() const { return width_; }
  int height() const { return height_; }
  // The pixel containing `at` (px of the image).
  Rgba at(Vec2 at) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> pixels_;  // 0x00RRGGBB, rows top down
};

// Pixels per metre recorded in the file's pHYs chunk, or 0 without one.
std::uint32_t pngPixelsPerMetre(const std::string& path);

bool near(const Rgba& a, const Rgba& b, double tolerance = 3.0 / 255);
std::string describe(const Rgba& c);

}  // namespace fdit::viz::test
