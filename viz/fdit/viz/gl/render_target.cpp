#include "fdit/viz/gl/render_target.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "fdit/viz/gl/gl_api.h"
#include "fdit/viz/gl/texture_parameters.h"

namespace fdit::viz {

GlRenderTarget::~GlRenderTarget() {
  release();
}

void GlRenderTarget::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  if (depth_ != 0) glDeleteRenderbuffers(1, &depth_);
  framebuffer_ = texture_ = depth_ = 0;
  width_ = height_ = 0;
}

void GlRenderTarget::bind(int width, int height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("a render target's size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  if (framebuffer_ != 0 && width == width_ && height == height_) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    return;
  }
  release();
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  setSmoothClampedTexture();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    throw std::runtime_error("cannot make a " + std::to_string(width) + "x" +
                             std::to_string(height) + " framebuffer (status " +
                             std::to_string(status) + ")");
  }
  width_ = width;
  height_ = height;
}

void GlRenderTarget::unbind() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

RgbImage GlRenderTarget::read() {
  RgbImage image;
  if (framebuffer_ == 0) return image;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  image.width = width_;
  image.height = height_;
  image.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* from = rgba.data() + static_cast<std::size_t>(height_ - 1 - y) * width_ * 4;
    std::uint8_t* to = image.rgb.data() + static_cast<std::size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x) {
      to[3 * x] = from[4 * x];
      to[3 * x + 1] = from[4 * x + 1];
      to[3 * x + 2] = from[4 * x + 2];
    }
  }
  return image;
}

}  // namespace fdit::viz
