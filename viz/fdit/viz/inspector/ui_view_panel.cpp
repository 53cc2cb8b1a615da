#include <imgui.h>

#include "fdit/process/shell_quote.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"
#include "fdit/viz/render/option_text.h"

namespace fdit::viz {
namespace {

void drawLayers(UiFrame& ui) {
  if (!ImGui::BeginTable("layers", 3, ImGuiTableFlags_SizingStretchSame)) return;
  for (const std::string& name : layerNames()) {
    ImGui::TableNextColumn();
    bool Layers::*field = layerField(name);
    bool on = ui.shown.layers.*field;
    if (ImGui::Checkbox(name.c_str(), &on)) ui.next.layers.*field = on;
  }
  ImGui::EndTable();
}

// One axis of the slice: a combo of the run's axes.
void axisCombo(UiFrame& ui, const char* label, bool is_x) {
  const Slice& slice = ui.figure->slice();
  const std::size_t current = is_x ? slice.axis_x : slice.axis_y;
  const std::string preview = axisName(ui.frame, current);
  ImGui::SetNextItemWidth(ui.frame.axis_names.empty() ? 80 : 130);
  if (!ImGui::BeginCombo(label, preview.c_str())) return;
  for (std::size_t i = 0; i < ui.frame.dimension(); ++i) {
    const std::string name = axisName(ui.frame, i) + "##" + std::to_string(i);
    if (!ImGui::Selectable(name.c_str(), i == current)) continue;
    auto dims = std::make_pair(slice.axis_x, slice.axis_y);
    std::size_t& mine = is_x ? dims.first : dims.second;
    std::size_t& other = is_x ? dims.second : dims.first;
    if (other == i) other = mine;  // choosing the other axis swaps them
    mine = i;
    ui.next.dims = dims;
  }
  ImGui::EndCombo();
}

void drawSliceChoice(UiFrame& ui) {
  if (ui.figure != nullptr && ui.frame.dimension() > 2) {
    axisCombo(ui, "x axis", true);
    ImGui::SameLine();
    axisCombo(ui, "y axis", false);
    ImGui::SameLine();
    ImGui::BeginDisabled(!ui.shown.dims);
    if (ImGui::Button("auto")) ui.next.dims.reset();
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
      ImGui::SetTooltip("the axes along which the step's ellipsoid reaches furthest");
    }
  }
  ImGui::SetNextItemWidth(110);
  const char* zoom = ui.shown.window ? "pointer" : zoomName(ui.shown.zoom);
  if (ImGui::BeginCombo("zoom", zoom)) {
    for (const Zoom z : {Zoom::kBounds, Zoom::kQuery, Zoom::kSteps}) {
      if (ImGui::Selectable(zoomName(z), !ui.shown.window && z == ui.shown.zoom)) {
        ui.next.zoom = z;
        ui.next.window.reset();
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("or the wheel over the plot; drag to move, double-click to undo");
  }
  ImGui::SameLine();
  float scale = static_cast<float>(ui.shown.font_scale);
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("text size", &scale, 0.6f, 1.8f, "%.2f")) ui.next.font_scale = scale;
}

void drawRenderLine(UiFrame& ui, const Rect& page) {
  const RenderRequest request =
      ui.session.renderRequest(ui.shown, {page.width, page.height}, "figure.png");
  std::vector<std::string> words = renderArguments(request);
  words.insert(words.begin(), {"fdit", "render"});
  const std::string line = process::shellLine(words);
  ImGui::PushFont(ui.fonts.mono);
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("%s", line.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopFont();
  if (ImGui::SmallButton("copy")) ImGui::SetClipboardText(line.c_str());
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ui.copy_button = {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

}  // namespace

void drawViewPanel(UiFrame& ui, const Rect& page) {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  drawLayers(ui);
  drawSliceChoice(ui);
  ImGui::Spacing();
  ImGui::TextDisabled("The same figure as a file:");
  drawRenderLine(ui, page);
}

}  // namespace fdit::viz
