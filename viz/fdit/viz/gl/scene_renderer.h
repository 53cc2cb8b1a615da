#pragma once

// Rasterises a DrawList with OpenGL into whatever framebuffer is bound: the OSMesa buffer
// (osmesa/offscreen_view.h), a render target the inspector shows as an image
// (render_target.h), or a WebGL2 canvas. It makes no context and reads nothing back; the
// caller owns the surface. Shaded, lit shapes, a grid on z = 0, translucent layers each drawn
// as one surface; every shape is one instanced draw call a layer, so thousands of sample dots
// cost a few calls.
//
//   OsmesaSurface surface(w, h);            // or any current GL 3.3 core / ES 3.0 context
//   GlSceneRenderer renderer;               // compiles its shaders, uploads its meshes
//   renderer.draw(drawing, camera, w, h);   // into the bound framebuffer

#include <cstdint>
#include <memory>

#include "fdit/viz/gl/camera.h"
#include "fdit/viz/gl/draw_list.h"
#include "fdit/viz/gl/gl_program.h"

namespace fdit::viz {

class GlSceneRenderer {
 public:
  // Needs a current context of the dialect's kind. std::runtime_error when the shaders do not
  // build. The GL objects it makes belong to that context: destroy the renderer while it is
  // still current.
  explicit GlSceneRenderer(GlslDialect dialect = defaultGlslDialect());
  ~GlSceneRenderer();
  GlSceneRenderer(const GlSceneRenderer&) = delete;
  GlSceneRenderer& operator=(const GlSceneRenderer&) = delete;

  // Clears the viewport (0, 0, width, height) of the bound framebuffer to the drawing's
  // background and draws it seen through `camera`. Leaves blending, depth test and the
  // polygon offset as it found them off (and the depth mask on).
  void draw(const DrawList& drawing, const Camera& camera, int width, int height);

 private:
  struct Gpu;
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace fdit::viz
