#pragma once

// An OpenGL 3.3 core context drawing into memory (OSMesa, Mesa's software renderer): no
// display, no GPU. The offscreen inspector draws into it and reads the picture back.

#include <cstdint>
#include <vector>

#include "arm3d/rgb_image.h"

struct osmesa_context;

namespace fdit::viz {

class OsmesaSurface {
 public:
  // Creates the context and makes it current on this thread. std::runtime_error when OSMesa
  // cannot, or the size is beyond what its OpenGL draws.
  OsmesaSurface(int width, int height);
  ~OsmesaSurface();
  OsmesaSurface(const OsmesaSurface&) = delete;
  OsmesaSurface& operator=(const OsmesaSurface&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for GL to finish, then copies the pixels out, rows top down.
  RgbImage read() const;

 private:
  osmesa_context* context_ = nullptr;
  int width_, height_;
  std::vector<std::uint8_t> rgba_;  // rows bottom up, as GL counts them
};

}  // namespace fdit::viz
