#include "fdit/viz/inspector/offscreen_inspector.h"

// The gl* entry points come straight from libOSMesa (docs/design.md, "Toolchain facts": no libGL in
// the process).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <chrono>

#include "fdit/viz/inspector/gl3_renderer.h"
#include "fdit/viz/inspector/inspector_context.h"
#include "fdit/viz/osmesa/osmesa_surface.h"

namespace fdit::viz {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// In the order they must be made (and, reversed, undone): GL context, ImGui context, the
// renderer that needs both.
struct OffscreenInspector::Parts {
  OsmesaSurface surface;
  InspectorContext context;
  Gl3Renderer renderer;
  InspectorUi ui;

  Parts(int width, int height) : surface(width, height, 0), ui(context.fonts()) {}
};

OffscreenInspector::OffscreenInspector(int width, int height) {
  const auto t0 = std::chrono::steady_clock::now();
  parts_ = std::make_unique<Parts>(width, height);
  setup_ms_ = since(t0);
}

OffscreenInspector::~OffscreenInspector() = default;

const InspectorFonts& OffscreenInspector::fonts() const {
  return parts_->context.fonts();
}

InspectorScreenshot OffscreenInspector::capture(InspectorSession& session, InspectorState& state,
                                                int frames, const Input& input) {
  frames = std::max(frames, 2);
  const int w = parts_->surface.width(), h = parts_->surface.height();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
  io.DisplayFramebufferScale = ImVec2(1, 1);
  io.DeltaTime = 1.0f / 60;
  for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = k;

  InspectorScreenshot shot;
  shot.setup_ms = setup_ms_;
  double later = 0;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t pictures = parts_->ui.view3dPictures();
    // No pointer over any window (no hover highlights or tooltips), no keys, unless asked.
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    io.MouseWheel = 0;
    std::fill(std::begin(io.MouseDown), std::end(io.MouseDown), false);
    std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
    if (input) input(io, i);
    ImGui::NewFrame();
    shot.layout = parts_->ui.draw(session, state);
    ImGui::Render();
    glClearColor(static_cast<float>(kPanelBackground.r), static_cast<float>(kPanelBackground.g),
                 static_cast<float>(kPanelBackground.b), 1);
    glClear(GL_COLOR_BUFFER_BIT);
    parts_->renderer.render(*ImGui::GetDrawData(), w, h);
    glFinish();
    const double ms = since(t0);
    (i == 0 ? shot.first_frame_ms : later) += ms;
    shot.frames_ms.push_back(ms);
    shot.redrew_3d.push_back(parts_->ui.view3dPictures() != pictures);
  }
  shot.frame_ms = later / (frames - 1);
  shot.image = parts_->surface.read();
  return shot;
}

}  // namespace fdit::viz
