#include "fdit/viz/osmesa/offscreen_view.h"

#include <stdexcept>

#include "fdit/viz/gl/scene_renderer.h"
#include "fdit/viz/osmesa/osmesa_surface.h"

namespace fdit::viz {

// In the order they must be made: the context, then the renderer's GL objects in it.
struct OffscreenView::Impl {
  std::unique_ptr<OsmesaSurface> surface;
  std::unique_ptr<GlSceneRenderer> renderer;

  void makeCurrent(int w, int h) {
    try {
      if (surface) {
        surface->resize(w, h);
      } else {
        surface = std::make_unique<OsmesaSurface>(w, h, 24);
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("3D view: ") + e.what());
    }
    if (!renderer) renderer = std::make_unique<GlSceneRenderer>(GlslDialect::kGlsl330Core);
  }
  ~Impl() {
    renderer.reset();  // while the context still exists
    surface.reset();
  }
};

OffscreenView::OffscreenView() : impl_(std::make_unique<Impl>()) {}
OffscreenView::~OffscreenView() = default;

RgbImage OffscreenView::render(const DrawList& drawing, const Camera& camera,
                               const ViewSize& size) {
  if (size.width < 1 || size.height < 1 || size.supersample < 1) {
    throw std::invalid_argument("3D view: size and supersampling must be positive");
  }
  checkViewBudget(size);
  const int s = size.supersample, w = size.width * s, h = size.height * s;
  impl_->makeCurrent(w, h);
  impl_->renderer->draw(drawing, camera, w, h);
  // Average s x s blocks and turn the rows top down.
  return impl_->surface->read(s);
}

}  // namespace fdit::viz
