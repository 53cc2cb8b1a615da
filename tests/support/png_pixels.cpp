#include "support/png_pixels.h"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace fdit::viz::test {

PngPixels::PngPixels(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throw std::runtime_error("cannot read PNG " + path);
  }
  width_ = cairo_image_surface_get_width(s);
  height_ = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  pixels_.resize(static_cast<std::size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < width_; ++x)
      pixels_[static_cast<std::size_t>(y) * width_ + x] = row[x] & 0xFFFFFF;
  }
  cairo_surface_destroy(s);
}

Rgba PngPixels::at(Vec2 p) const {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("pixel outside the image");
  }
  const std::uint32_t v = pixels_[static_cast<std::size_t>(y) * width_ + x];
  return {((v >> 16) & 0xFF) / 255.0, ((v >> 8) & 0xFF) / 255.0, (v & 0xFF) / 255.0};
}

std::uint32_t pngPixelsPerMetre(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto be32 = [&bytes](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  // Chunks after the 8-byte signature: length, type, data, CRC.
  for (std::size_t at = 8; at + 8 <= bytes.size();) {
    const std::uint32_t length = be32(at);
    if (bytes.compare(at + 4, 4, "pHYs") == 0 && length == 9) return be32(at + 8);
    at += 12 + length;
  }
  return 0;
}

bool near(const Rgba& a, const Rgba& b, double tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

std::string describe(const Rgba& c) {
  char text[48];
  std::snprintf(text, sizeof text, "#%06X", c.hex());
  return text;
}

}  // namespace fdit::viz::test
