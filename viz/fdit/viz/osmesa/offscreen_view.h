#pragma once

#include <memory>
#include <string>

#include "fdit/viz/common/rgb_image.h"
#include "fdit/viz/gl/camera.h"
#include "fdit/viz/gl/draw_list.h"
#include "fdit/viz/gl/view_size.h"

namespace fdit::viz {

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
