#pragma once

// A framebuffer of its own in the current context: an RGBA colour texture and a depth buffer.
// The inspector draws its 3D view into one and shows the texture as an image, whatever the
// context is (OSMesa offscreen, the GLFW window, later WebGL2).

#include <cstdint>

#include "fdit/viz/common/rgb_image.h"

namespace fdit::viz {

class GlRenderTarget {
 public:
  // Makes nothing until the first bind. Destroy it while its context is current.
  GlRenderTarget() = default;
  ~GlRenderTarget();
  GlRenderTarget(const GlRenderTarget&) = delete;
  GlRenderTarget& operator=(const GlRenderTarget&) = delete;

  // Binds the framebuffer for drawing, (re)making its buffers when the size changed.
  // std::runtime_error when GL cannot make a complete framebuffer of that size.
  void bind(int width, int height);
  // Binds the context's own framebuffer again (0: the window's, or OSMesa's buffer).
  static void unbind();

  int width() const { return width_; }
  int height() const { return height_; }
  // The colour texture's GL name, for ImGui::Image (0 before the first bind).
  std::uint32_t texture() const { return texture_; }
  // The picture as drawn, rows top down (binds the target to read it).
  RgbImage read();

 private:
  void release();

  std::uint32_t framebuffer_ = 0, texture_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace fdit::viz
