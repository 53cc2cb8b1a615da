#include "fdit/viz/inspector/inspector_ui.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>

#include "fdit/viz/inspector/dot_layers.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;

struct KeyBinding {
  ImGuiKey imgui;
  InspectorKey inspector;
};
constexpr KeyBinding kKeys[] = {
    {ImGuiKey_LeftArrow, InspectorKey::kLeft}, {ImGuiKey_RightArrow, InspectorKey::kRight},
    {ImGuiKey_UpArrow, InspectorKey::kUp},     {ImGuiKey_DownArrow, InspectorKey::kDown},
    {ImGuiKey_PageUp, InspectorKey::kPageUp},  {ImGuiKey_PageDown, InspectorKey::kPageDown},
    {ImGuiKey_Home, InspectorKey::kHome},      {ImGuiKey_End, InspectorKey::kEnd},
};

bool sameMoment(const Moment& a, const Moment& b) {
  return a.kind == b.kind && a.batch == b.batch && a.time == b.time && a.query == b.query &&
         a.step == b.step;
}

void place(const Rect& r) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(r.x), static_cast<float>(r.y)));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(r.width), static_cast<float>(r.height)));
}

}  // namespace

InspectorLayout inspectorLayout(double width, double height, bool with_3d) {
  // Whole pixels throughout: the view's size is the page of the `fdit render` line it offers
  // to copy, and a command line's --size takes whole pixels.
  width = std::floor(width);
  height = std::floor(height);
  // The panel column holds tables of numbers: about 60 characters of the panel font.
  const double side = std::round(std::clamp(0.28 * width, 320.0, 470.0));
  // Four rows of widgets; a narrow timeline puts the query finders on a fifth.
  const double timeline = timelineIsNarrow(width - side) ? 146 : 118;
  InspectorLayout l;
  l.side = {width - side, 0, side, height};
  l.view = {0, 0, std::max(1.0, width - side), std::max(1.0, height - timeline)};
  l.timeline = {0, l.view.bottom(), l.view.width, height - l.view.height};
  if (with_3d) {
    const double half = std::floor(l.view.width / 2);
    l.view3d = {half, 0, l.view.width - half, l.view.height};
    l.view.width = half;
  }
  return l;
}

InspectorUi::InspectorUi(const InspectorFonts& fonts) : fonts_(fonts) {}
InspectorUi::~InspectorUi() = default;

std::uint64_t InspectorUi::dotLayersRasterised() const {
  return dot_layers_ ? dot_layers_->rasterised() : 0;
}

std::uint64_t InspectorUi::view3dPictures() const {
  return view3d_ ? view3d_->pictures() : 0;
}

InspectorLayout InspectorUi::draw(InspectorSession& session, InspectorState& state) {
  ImGuiIO& io = ImGui::GetIO();
  const std::uint64_t replays_before = session.replays();
  const bool with_3d = state.view3d && session.frames().scene().robot != nullptr;
  const InspectorLayout layout = inspectorLayout(io.DisplaySize.x, io.DisplaySize.y, with_3d);

  // A move is taken only when the trace can show it; otherwise the state stays and says why.
  auto adopt = [&](const InspectorState& candidate) {
    try {
      session.frame(candidate);
      if (!sameMoment(candidate.moment, state.moment)) status_.clear();
      state = candidate;
    } catch (const std::exception& e) {
      status_ = e.what();
    }
  };
  if (!io.WantTextInput) {
    for (const KeyBinding& k : kKeys) {
      if (!ImGui::IsKeyPressed(ImGui::GetKeyIndex(k.imgui), true)) continue;
      InspectorState candidate = state;
      try {
        if (pressKey(session.navigator(), candidate, k.inspector)) adopt(candidate);
      } catch (const std::exception& e) {
        status_ = e.what();
      }
    }
  }

  InspectorState next = state;
  if (!dot_layers_) dot_layers_ = std::make_unique<DotLayers>();
  UiFrame ui{session, state, next, fonts_, status_, session.frame(state), dot_layers_.get()};

  place(layout.view);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##slice", nullptr,
               kFixed | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoScrollWithMouse);
  drawSliceView(ui, layout.view);
  ImGui::End();
  ImGui::PopStyleVar();

  if (with_3d) {
    if (!view3d_) view3d_ = std::make_unique<View3d>();
    place(layout.view3d);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::Begin("##view3d", nullptr,
                 kFixed | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoScrollWithMouse);
    view3d_->draw(ui, layout.view3d);
    ImGui::End();
    ImGui::PopStyleVar();
  }

  place(layout.timeline);
  ImGui::Begin("##timeline", nullptr, kFixed | ImGuiWindowFlags_NoDecoration);
  drawTimeline(ui, pick_rule_, timelineIsNarrow(layout.timeline.width));
  ImGui::End();

  place(layout.side);
  const std::string file = std::filesystem::path(session.frames().path()).filename().string();
  const std::string title = "fdit inspect \xC2\xB7 " + file + "###side";
  ImGui::Begin(title.c_str(), nullptr, kFixed);
  drawRunPanel(ui);
  drawQueryPanel(ui);
  drawDimensionPanel(ui);
  drawViewPanel(ui, layout.view);
  ImGui::End();
  copy_button_ = ui.copy_button;

  adopt(next);
  // A frame that replayed nothing has time to spare: replay ahead, so that the first jump to
  // any part of the run starts near a kept state (a few ms a frame until the log is done).
  if (session.replays() == replays_before) session.frames().warm(std::chrono::milliseconds(4));
  return layout;
}

}  // namespace fdit::viz
