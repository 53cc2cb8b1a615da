#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdit/viz/common/palette.h"

namespace fdit::viz {

// An 8-bit RGB picture, rows top down: what the 3D view hands to the PNG writer and tests.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  const std::uint8_t* row(int y) const { return rgb.data() + 3 * width * y; }
  Rgba at(int x, int y) const;
};

// Writes the image as PNG (the slice writer's libpng encoder), complete or not at all
// (OutputFile). Throws std::runtime_error when the file cannot be written.
void writePng(const RgbImage& image, const std::string& path);

}  // namespace fdit::viz
