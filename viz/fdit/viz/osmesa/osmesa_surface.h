#pragma once

// An OpenGL 3.3 core context drawing into memory (OSMesa, Mesa's software renderer): no
// display, no GPU. The 3D view and the offscreen inspector draw into it and read the picture
// back. The gl* entry points come straight from libOSMesa: an executable using this must not
// link libGL (docs/design.md, "Toolchain facts"), or glvnd takes every call.

#include <cstdint>
#include <vector>

#include "fdit/viz/common/rgb_image.h"

struct osmesa_context;

namespace fdit::viz {

class OsmesaSurface {
 public:
  // Creates the context (with `depth_bits` of depth buffer) drawing into a width x height
  // buffer, current on this thread. std::invalid_argument for a size below 1,
  // std::runtime_error when OSMesa cannot, or the size is beyond what its OpenGL draws.
  OsmesaSurface(int width, int height, int depth_bits = 24);
  ~OsmesaSurface();
  OsmesaSurface(const OsmesaSurface&) = delete;
  OsmesaSurface& operator=(const OsmesaSurface&) = delete;

  // Points the context at a new width x height buffer and makes it current; what GL objects
  // the context holds (programs, meshes) stay valid. Same errors as the constructor.
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for GL to finish, then copies the picture out, rows top down, every s x s block of
  // the buffer averaged into one pixel (s = 1: as drawn; the buffer must be a multiple of s).
  RgbImage read(int supersample = 1) const;

 private:
  osmesa_context* context_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> rgba_;  // rows bottom up, as GL counts them
};

}  // namespace fdit::viz
