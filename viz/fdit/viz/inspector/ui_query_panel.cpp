#include <imgui.h>

#include <cmath>

#include "fdit/viz/common/palette.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

ImVec4 colour(const Rgba& c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), 1};
}
// The figure's red and blue, lightened to read on the dark panel.
ImVec4 signColour(int sign) {
  return colour(mix(sign > 0 ? palette::kValidSample : palette::kInvalidSample, {1, 1, 1}, 0.35));
}

double norm(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum);
}

// The semi-axes of a step's ellipsoid: radius * v_i (axis model), or along / across.
std::string semiAxes(const trace::Ellipsoid& e) {
  if (e.model == "oriented") {
    return number(e.radius * e.along_scale) + " along, " + number(e.radius * e.across_scale) +
           " across";
  }
  std::vector<double> axes;
  for (double v : e.v) axes.push_back(e.radius * v);
  return vectorText(axes);
}

// A table of `rows` rows and a header that scrolls past `most` rows.
bool beginTable(const char* id, int columns, std::size_t rows, std::size_t most) {
  ImGuiTableFlags flags =
      ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  ImVec2 size(0, 0);
  if (rows > most) {
    flags |= ImGuiTableFlags_ScrollY;
    const float row = ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().CellPadding.y;
    size.y = static_cast<float>(most + 1) * row;
  }
  return ImGui::BeginTable(id, columns, flags, size);
}

void drawSteps(UiFrame& ui, const trace::QueryEvent& q) {
  if (!beginTable("steps", 6, q.steps.size(), 9)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* name : {"step", "\xE2\x88\x92", "+", "\xCE\xA6", "\xCF\x81", "|F|"}) {
    ImGui::TableSetupColumn(name);
  }
  ImGui::TableHeadersRow();
  ImGui::PushFont(ui.fonts.mono);
  for (std::size_t i = 0; i < q.steps.size(); ++i) {
    const trace::RefinementStep& s = q.steps[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const std::string label = std::to_string(i) + (i == q.chosen_step ? " \xE2\x9C\x93" : "") +
                              "##step" + std::to_string(i);
    if (ImGui::Selectable(label.c_str(), i == ui.frame.step, ImGuiSelectableFlags_SpanAllColumns)) {
      ui.next.moment.step = i;
      ui.next.highlighted_charge.reset();
    }
    ImGui::TableNextColumn();
    ImGui::TextColored(signColour(-1), "%u", s.negatives);
    ImGui::TableNextColumn();
    ImGui::TextColored(signColour(1), "%u", s.positives);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(number(s.phi, 3).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(number(s.ellipsoid.radius, 3).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(number(norm(s.resultant), 3).c_str());
  }
  ImGui::PopFont();
  ImGui::EndTable();
}

void drawStep(const trace::RefinementStep& s) {
  if (!ImGui::BeginTable("step", 2, ImGuiTableFlags_SizingFixedFit)) return;
  tableRow("ellipsoid", s.ellipsoid.model + (s.step == 0 ? " (the ball)" : "") +
                            ", \xCF\x81 = " + number(s.ellipsoid.radius));
  if (s.ellipsoid.model == "oriented") {
    tableRow("axis", vectorText(s.ellipsoid.axis_direction));
  } else {
    tableRow("v", vectorText(s.ellipsoid.v));
  }
  tableRow("semi-axes", semiAxes(s.ellipsoid));
  tableRow("shaped by", vectorText(s.direction));
  tableRow("resultant F", vectorText(s.resultant) + ", |F| = " + number(norm(s.resultant)));
  ImGui::EndTable();
}

void drawCharges(UiFrame& ui, const trace::RefinementStep& s) {
  if (s.charges.empty()) {
    ImGui::TextDisabled("no charges recorded (a summary trace)");
    return;
  }
  if (!beginTable("charges", 5, s.charges.size(), 8)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* name : {"id", "sign", "d", "d_v", "|F_i|"}) ImGui::TableSetupColumn(name);
  ImGui::TableHeadersRow();
  ImGui::PushFont(ui.fonts.mono);
  for (std::size_t i = 0; i < s.charges.size(); ++i) {
    const trace::Charge& c = s.charges[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const std::string label = std::to_string(c.id) + "##charge" + std::to_string(i);
    ImGui::Selectable(label.c_str(), ui.shown.highlighted_charge == i,
                      ImGuiSelectableFlags_SpanAllColumns);
    if (ImGui::IsItemHovered()) ui.next.highlighted_charge = i;
    ImGui::TableNextColumn();
    ImGui::TextColored(signColour(c.sign), c.sign > 0 ? "+ valid" : "\xE2\x88\x92 invalid");
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(number(c.distance, 3).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(number(c.metric_distance, 3).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(number(norm(c.force), 3).c_str());
  }
  ImGui::PopFont();
  ImGui::EndTable();
}

}  // namespace

void drawQueryPanel(UiFrame& ui) {
  ui.next.highlighted_charge.reset();  // until the pointer is on a row of the charge table
  const SliceFrame& f = ui.frame;
  if (!ImGui::CollapsingHeader(f.query ? "Query###moment" : "State###moment",
                               ImGuiTreeNodeFlags_DefaultOpen)) {
    return;
  }
  if (!f.query) {
    std::size_t invalid = 0;
    for (const FrameSample& x : f.samples) invalid += x.valid ? 0 : 1;
    if (ImGui::BeginTable("state", 2, ImGuiTableFlags_SizingFixedFit)) {
      tableRow("samples", std::to_string(f.samples.size()) + " live (" + std::to_string(invalid) +
                              " invalid)");
      tableRow("tree", std::to_string(f.tree.size()) + " edges");
      tableRow("path", f.path.empty() ? std::string("none yet")
                                      : std::to_string(f.path.size()) + " vertices, cost " +
                                            number(f.best_cost));
      ImGui::EndTable();
    }
    ImGui::TextDisabled("No query shown: \xE2\x86\x93 or the query slider shows one.");
    return;
  }
  const trace::QueryEvent& q = *ui.frame.query;
  const trace::RefinementStep& s = q.steps[ui.frame.step];
  ImGui::PushFont(ui.fonts.ui_bold);
  ImGui::Text("k = %u   \xE2\x88\x92 %u   + %u   \xCE\xA6 = %s", q.k, s.negatives, s.positives,
              number(s.phi, 3).c_str());
  ImGui::PopFont();
  ImGui::TextDisabled("%s, %zu steps, chosen %u, %zu neighbours at vertex %u",
                      q.elliptical ? "elliptical" : "Euclidean k-NN", q.steps.size(), q.chosen_step,
                      q.neighbours.size(), q.vertex);
  drawSteps(ui, q);
  drawStep(s);
  const std::string charges = "Charges of step " + std::to_string(ui.frame.step) + " (" +
                              std::to_string(s.charges.size()) + ")###charges";
  if (ImGui::CollapsingHeader(charges.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) {
    drawCharges(ui, s);
  }
}

}  // namespace fdit::viz
