#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/gl/render_target.h"
#include "fdit/viz/gl/scene_renderer.h"
#include "fdit/viz/inspector/imgui_canvas.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

// What a picture was drawn for: when none of it changes, the texture is shown again as it is.
struct PictureKey {
  std::uint64_t query = 0;
  std::size_t step = 0;
  int width = 0, height = 0;
  double azimuth = 0, elevation = 0, zoom = 0;
  bool operator==(const PictureKey& o) const {
    return query == o.query && step == o.step && width == o.width && height == o.height &&
           azimuth == o.azimuth && elevation == o.elevation && zoom == o.zoom;
  }
};

Camera orbitOf(const InspectorState& state, const QueryView& view, double aspect) {
  Camera camera =
      framingCamera(queryFraming(view), state.orbit_azimuth, state.orbit_elevation, aspect);
  camera.eye = camera.target + state.orbit_zoom * (camera.eye - camera.target);
  return camera;
}

// A drag turns the camera about the tool point, the wheel moves it nearer or farther, a double
// click puts it back.
void orbitByPointer(UiFrame& ui, const Rect& picture) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool over = ImGui::IsWindowHovered() && io.MousePos.x >= picture.x &&
                    io.MousePos.x < picture.right() && io.MousePos.y >= picture.y &&
                    io.MousePos.y < picture.bottom();
  if (!over) return;
  if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    ui.next.orbit_azimuth = InspectorState::kOrbitAzimuth;
    ui.next.orbit_elevation = InspectorState::kOrbitElevation;
    ui.next.orbit_zoom = 1;
    return;
  }
  if (io.MouseWheel != 0) {
    ui.next.orbit_zoom =
        std::clamp(ui.shown.orbit_zoom * std::pow(0.88, io.MouseWheel), 0.05, 20.0);
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1)) {
    ui.next.orbit_azimuth = std::fmod(ui.shown.orbit_azimuth - 0.4 * io.MouseDelta.x, 360.0);
    ui.next.orbit_elevation =
        std::clamp(ui.shown.orbit_elevation + 0.4 * io.MouseDelta.y, -85.0, 85.0);
  }
}

}  // namespace

struct View3d::Parts {
  GlRenderTarget target;
  std::unique_ptr<GlSceneRenderer> renderer;  // made in the context current at the first draw
  std::optional<std::pair<std::uint64_t, std::size_t>> view_of;  // query, step
  std::unique_ptr<QueryView> view;
  std::optional<PictureKey> picture;
};

View3d::View3d() : parts_(std::make_unique<Parts>()) {}
View3d::~View3d() = default;

void View3d::draw(UiFrame& ui, const Rect& page) {
  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 origin(static_cast<float>(page.x), static_cast<float>(page.y));
  list->AddRectFilled(
      origin,
      ImVec2(origin.x + static_cast<float>(page.width), origin.y + static_cast<float>(page.height)),
      IM_COL32_WHITE);
  const SliceFrame& frame = ui.frame;
  if (frame.currentStep() == nullptr) {
    list->AddText(ImVec2(origin.x + 12, origin.y + 12), IM_COL32(60, 60, 60, 255),
                  "3D view: choose a query (the query slider, or a --pick rule)");
    return;
  }
  Parts& p = *parts_;
  const auto at = std::make_pair(frame.query->query, frame.step);
  try {
    if (!p.view || p.view_of != at) {
      QueryViewOptions options;
      options.decades = queryDecades(frame);  // one size scale for the query's steps
      p.view =
          std::make_unique<QueryView>(buildQueryView(ui.session.frames().scene(), frame, options));
      p.view_of = at;
      p.picture.reset();
    }
    const QueryFigure figure(frame, *p.view, {page.width, page.height});
    const Rect& block = figure.picture();
    const PictureKey key{at.first,
                         at.second,
                         static_cast<int>(block.width),
                         static_cast<int>(block.height),
                         ui.shown.orbit_azimuth,
                         ui.shown.orbit_elevation,
                         ui.shown.orbit_zoom};
    if (!p.picture || !(*p.picture == key)) {
      if (!p.renderer) p.renderer = std::make_unique<GlSceneRenderer>();
      p.target.bind(key.width, key.height);
      p.renderer->draw(p.view->figure.drawing,
                       orbitOf(ui.shown, *p.view, block.width / block.height), key.width,
                       key.height);
      GlRenderTarget::unbind();
      p.picture = key;
      ++pictures_;
    }
    const ImVec2 top(origin.x + static_cast<float>(block.x),
                     origin.y + static_cast<float>(block.y));
    const ImVec2 bottom(top.x + static_cast<float>(block.width),
                        top.y + static_cast<float>(block.height));
    // GL's rows run bottom up: the texture is shown flipped.
    list->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(p.target.texture())),
                   top, bottom, ImVec2(0, 1), ImVec2(1, 0));
    ImGuiCanvas canvas(list, ui.fonts, {page.x, page.y});
    figure.drawAnnotations(canvas);
    orbitByPointer(ui, {page.x + block.x, page.y + block.y, block.width, block.height});
  } catch (const std::exception& e) {
    list->AddText(ImVec2(origin.x + 12, origin.y + 12), IM_COL32(120, 30, 30, 255), e.what());
  }
}

}  // namespace fdit::viz
