#include "fdit/viz/osmesa/offscreen_view.h"

#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "fdit/viz/common/image_budget.h"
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

ViewSize parseViewSize(const std::string& text) {
  ViewSize size;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> size.width >> x >> size.height) || x != 'x' || !in.eof() || size.width < 16 ||
      size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw std::invalid_argument("expected WIDTHxHEIGHT, each 16..8192");
  }
  return size;
}

void checkViewBudget(const ViewSize& size) {
  // llvmpipe's largest framebuffer; in memory, the colour and depth buffers of the
  // supersampled view (4 bytes a pixel each) and the image read back from them.
  constexpr int kMaxSide = 16384;
  constexpr std::uint64_t kBytesPerPixel = 4 + 4 + 4;
  const double s = size.supersample;
  checkImageBudget(size.width * s, size.height * s, kBytesPerPixel, kMaxSide);
}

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
