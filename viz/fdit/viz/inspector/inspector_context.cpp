#include "fdit/viz/inspector/inspector_context.h"

#include <imgui.h>

namespace fdit::viz {
namespace {

ImVec4 rgba(const Rgba& c, double a = 1) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
          static_cast<float>(a)};
}

// A dark, quiet theme, so the white slice is what the eye goes to; accents in the figure's
// orange (the search ellipse) mark what is selected.
void applyStyle(ImGuiStyle& style) {
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0;
  style.WindowBorderSize = 0;
  style.FrameRounding = 3;
  style.GrabRounding = 3;
  style.FramePadding = ImVec2(6, 3);
  style.ItemSpacing = ImVec2(7, 4);
  style.ItemInnerSpacing = ImVec2(5, 4);
  style.WindowPadding = ImVec2(10, 8);
  style.CellPadding = ImVec2(5, 1);
  style.ScrollbarSize = 12;
  style.IndentSpacing = 14;
  const Rgba accent = palette::kSearchEllipse;
  ImVec4* c = style.Colors;
  c[ImGuiCol_WindowBg] = rgba(kPanelBackground);
  c[ImGuiCol_ChildBg] = rgba(kPanelBackground);
  c[ImGuiCol_PopupBg] = rgba(mix(kPanelBackground, {0, 0, 0}, 0.2), 0.97);
  c[ImGuiCol_Text] = rgba({0.90, 0.91, 0.92});
  c[ImGuiCol_TextDisabled] = rgba({0.55, 0.57, 0.60});
  c[ImGuiCol_FrameBg] = rgba({0.21, 0.22, 0.245});
  c[ImGuiCol_FrameBgHovered] = rgba({0.27, 0.28, 0.31});
  c[ImGuiCol_FrameBgActive] = rgba({0.30, 0.31, 0.35});
  c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = rgba({0.11, 0.115, 0.13});
  c[ImGuiCol_Header] = rgba({0.24, 0.25, 0.28});
  c[ImGuiCol_HeaderHovered] = rgba({0.30, 0.31, 0.35});
  c[ImGuiCol_HeaderActive] = rgba(accent, 0.45);
  c[ImGuiCol_Button] = rgba({0.25, 0.26, 0.29});
  c[ImGuiCol_ButtonHovered] = rgba({0.33, 0.34, 0.38});
  c[ImGuiCol_ButtonActive] = rgba(accent, 0.6);
  // A slider over a few batches or steps has a wide grab: muted, so it does not shout.
  c[ImGuiCol_SliderGrab] = rgba(mix(accent, kPanelBackground, 0.45));
  c[ImGuiCol_SliderGrabActive] = rgba(accent);
  c[ImGuiCol_CheckMark] = rgba(accent);
  c[ImGuiCol_TableHeaderBg] = rgba({0.19, 0.20, 0.22});
  c[ImGuiCol_TableRowBgAlt] = rgba({1, 1, 1}, 0.03);
  c[ImGuiCol_Separator] = rgba({0.28, 0.29, 0.32});
}

}  // namespace

InspectorContext::InspectorContext(float ui_size) : context_(ImGui::CreateContext()) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  applyStyle(ImGui::GetStyle());
  fonts_ = loadInspectorFonts(*io.Fonts, ui_size);
}

InspectorContext::~InspectorContext() {
  ImGui::DestroyContext(context_);
}

}  // namespace fdit::viz
