#pragma once

#include "fdit/viz/gl/gl_api.h"

namespace fdit::viz {

// The texture bound to GL_TEXTURE_2D sampled as the pictures drawn here want it: smoothly
// between texels and never wrapped (a quad of a picture's own size then shows it exactly).
inline void setSmoothClampedTexture() {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace fdit::viz
