#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "fdit/viz/common/palette.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

ImU32 colour(const Rgba& c) {
  return IM_COL32(static_cast<int>(c.r * 255), static_cast<int>(c.g * 255),
                  static_cast<int>(c.b * 255), 255);
}

double largest(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// A bar in the current table cell: `share` of its width from the left (v_i), or signed from
// the middle (F_i).
void bar(double share, bool signed_bar, ImU32 fill) {
  ImDrawList* list = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetTextLineHeight();
  list->AddRectFilled(at, ImVec2(at.x + w, at.y + h), IM_COL32(255, 255, 255, 14));
  const float mid = signed_bar ? at.x + w / 2 : at.x;
  const float reach = static_cast<float>(std::clamp(share, -1.0, 1.0)) * (signed_bar ? w / 2 : w);
  list->AddRectFilled(ImVec2(std::min(mid, mid + reach), at.y + 2),
                      ImVec2(std::max(mid, mid + reach), at.y + h - 2), fill);
  if (signed_bar)
    list->AddLine(ImVec2(mid, at.y), ImVec2(mid, at.y + h), IM_COL32(200, 200, 200, 90));
  ImGui::Dummy(ImVec2(w, h));
}

}  // namespace

void drawDimensionPanel(UiFrame& ui) {
  const std::size_t n = ui.frame.dimension();
  const trace::RefinementStep* step = ui.frame.currentStep();
  if (n <= 2 || step == nullptr || ui.figure == nullptr) return;
  if (!ImGui::CollapsingHeader("Dimensions", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled(
      "semi-axis \xCF\x81\xC2\xB7v\xE1\xB5\xA2 and resultant F\xE1\xB5\xA2 "
      "per axis; x, y put the axis on the slice");
  ImGui::PopTextWrapPos();
  const trace::Ellipsoid& e = step->ellipsoid;
  const double v_max = largest(e.v), f_max = largest(step->resultant);
  const Slice& shown = ui.figure->slice();
  const ImGuiTableFlags flags =
      ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY;
  const float rows = static_cast<float>(std::min<std::size_t>(n, 16));
  if (!ImGui::BeginTable("dims", 4, flags,
                         ImVec2(0, rows * ImGui::GetFrameHeightWithSpacing() + 4))) {
    return;
  }
  ImGui::TableSetupColumn("axis", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("v", ImGuiTableColumnFlags_WidthStretch, 1);
  ImGui::TableSetupColumn("F", ImGuiTableColumnFlags_WidthStretch, 1);
  ImGui::TableSetupColumn("slice", ImGuiTableColumnFlags_WidthFixed, 56);
  for (std::size_t i = 0; i < n; ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const bool in_slice = i == shown.axis_x || i == shown.axis_y;
    ImGui::AlignTextToFramePadding();
    const std::string name = axisName(ui.frame, i);
    if (in_slice) {
      ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.2f, 1), "%s", name.c_str());
    } else {
      ImGui::TextUnformatted(name.c_str());
    }
    ImGui::TableNextColumn();
    const double v = i < e.v.size() ? e.v[i] : 1;
    bar(v_max > 0 ? v / v_max : 0, false, colour(palette::kSearchEllipse));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("\xCF\x81\xC2\xB7v = %s", number(e.radius * v).c_str());
    ImGui::TableNextColumn();
    const double f = i < step->resultant.size() ? step->resultant[i] : 0;
    bar(f_max > 0 ? f / f_max : 0, true, colour(palette::kResultantForce));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("F = %s", number(f).c_str());
    ImGui::TableNextColumn();
    // Choosing an axis the slice already shows on the other side swaps the two.
    auto choose = [&](bool as_x) {
      auto dims = std::make_pair(shown.axis_x, shown.axis_y);
      std::size_t& mine = as_x ? dims.first : dims.second;
      std::size_t& other = as_x ? dims.second : dims.first;
      if (other == i) other = mine;
      mine = i;
      ui.next.dims = dims;
    };
    if (ImGui::SmallButton(i == shown.axis_x ? "[x]" : "x")) choose(true);
    ImGui::SameLine(0, 2);
    if (ImGui::SmallButton(i == shown.axis_y ? "[y]" : "y")) choose(false);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace fdit::viz
