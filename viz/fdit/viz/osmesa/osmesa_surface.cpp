#include "fdit/viz/osmesa/osmesa_surface.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdit::viz {

OsmesaSurface::OsmesaSurface(int width, int height, int depth_bits) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            depth_bits,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  if (width < 1 || height < 1) {
    throw std::invalid_argument("the image size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) throw std::runtime_error("cannot create an OSMesa GL 3.3 context");
  try {
    resize(width, height);
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsmesaSurface::~OsmesaSurface() {
  OSMesaDestroyContext(context_);
}

void OsmesaSurface::resize(int width, int height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("the image size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  // A buffer of the same size is drawn over as it is (GL clears it): not zeroed again, which
  // at 2048x1536 costs more than the frame's PNG.
  rgba_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  if (!OSMesaMakeCurrent(context_, rgba_.data(), GL_UNSIGNED_BYTE, width, height)) {
    throw std::runtime_error("OSMesa cannot draw into a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  }
  GLint limits[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, limits);
  if (width > limits[0] || height > limits[1]) {
    throw std::runtime_error(std::to_string(width) + "x" + std::to_string(height) +
                             " is larger than OpenGL's " + std::to_string(limits[0]) + "x" +
                             std::to_string(limits[1]));
  }
  width_ = width;
  height_ = height;
}

RgbImage OsmesaSurface::read(int supersample) const {
  glFinish();
  const int s = supersample < 1 ? 1 : supersample;
  RgbImage image;
  image.width = width_ / s;
  image.height = height_ / s;
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                   3);
  const int norm = s * s;
  // Each output row: its s source rows summed into one row of sums first, then s sums at a
  // time averaged; plain loops over bytes that the compiler vectorises.
  const std::size_t row_bytes = 4 * static_cast<std::size_t>(width_);
  std::vector<std::uint16_t> sums(row_bytes);
  for (int y = 0; y < image.height; ++y) {
    std::fill(sums.begin(), sums.end(), 0);
    for (int dy = 0; dy < s; ++dy) {
      const std::uint8_t* src =
          rgba_.data() + static_cast<std::size_t>(height_ - 1 - (y * s + dy)) * row_bytes;
      for (std::size_t i = 0; i < row_bytes; ++i)
        sums[i] = static_cast<std::uint16_t>(sums[i] + src[i]);
    }
    std::uint8_t* dst = image.rgb.data() + 3 * static_cast<std::size_t>(y) * image.width;
    for (int x = 0; x < image.width; ++x) {
      const std::uint16_t* block = sums.data() + 4 * static_cast<std::size_t>(x) * s;
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dx = 0; dx < s; ++dx) sum += block[4 * dx + c];
        dst[3 * x + c] = static_cast<std::uint8_t>((sum + norm / 2) / norm);
      }
    }
  }
  return image;
}

}  // namespace fdit::viz
