#pragma once

#include <memory>
#include <string>

#include "fdit/viz/common/rgb_image.h"
#include "fdit/viz/gl/camera.h"
#include "fdit/viz/gl/draw_list.h"

namespace fdit::viz {

struct ViewSize {
  int width = 1024;
  int height = 768;
  int supersample = 2;  // renders width*s x height*s and averages s x s blocks (anti-aliasing)
};

// "1024x768": WIDTHxHEIGHT, each 16..8192 (supersample left at its default). Throws
// std::invalid_argument saying what was expected; callers add where the text came from.
ViewSize parseViewSize(const std::string& text);

// Throws std::invalid_argument when the view, supersampled, is more than OSMesa draws (16384
// px a side) or than the image memory limit allows (FDIT_MAX_IMAGE_BYTES): what render()
// checks first, and what a command checks before it reads anything.
void checkViewBudget(const ViewSize& size);

// The 3D view without a display: an OSMesa surface (osmesa_surface.h) with the GL scene
// renderer (gl/scene_renderer.h) drawing into it. The context is made on the first render and
// reused. One view per thread.
class OffscreenView {
 public:
  OffscreenView();
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  // Throws std::runtime_error when OpenGL cannot be set up or the size is beyond its limits.
  RgbImage render(const DrawList& drawing, const Camera& camera, const ViewSize& size);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdit::viz
