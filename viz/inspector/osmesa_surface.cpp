#include "inspector/osmesa_surface.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace fdit::viz {

OsmesaSurface::OsmesaSurface(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("the screenshot size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) throw std::runtime_error("cannot create an OSMesa GL 3.3 context");
  rgba_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(context_, rgba_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa cannot draw into a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  }
  GLint limits[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, limits);
  if (width > limits[0] || height > limits[1]) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error(std::to_string(width) + "x" + std::to_string(height) +
                             " is larger than OpenGL's " + std::to_string(limits[0]) + "x" +
                             std::to_string(limits[1]));
  }
}

OsmesaSurface::~OsmesaSurface() {
  OSMesaDestroyContext(context_);
}

RgbImage OsmesaSurface::read() const {
  glFinish();
  RgbImage image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = rgba_.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
    std::uint8_t* dst = image.rgb.data() + static_cast<std::size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
}

}  // namespace fdit::viz
