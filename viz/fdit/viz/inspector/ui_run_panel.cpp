#include <imgui.h>

#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

std::string withTime(const std::string& what, double seconds) {
  return what + " at " +
         (seconds < 1 ? number(seconds * 1e3, 3) + " ms" : number(seconds, 3) + " s");
}

}  // namespace

void drawRunPanel(UiFrame& ui) {
  const trace::Header& h = ui.session.header();
  const RunSummary& run = ui.session.run();
  const scene::Scene& scene = ui.session.frames().scene();
  if (!ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) return;

  ImGui::PushFont(ui.fonts.ui_bold);
  ImGui::Text("%s on %s", h.planner.c_str(), scene.name.c_str());
  ImGui::PopFont();
  ImGui::SameLine();
  ImGui::TextDisabled("%u-D \xC2\xB7 seed %u \xC2\xB7 %s detail", h.dimension, h.seed,
                      h.detail.c_str());
  for (const std::string& w : ui.session.frames().warnings()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1), "%s", w.c_str());
    ImGui::PopTextWrapPos();
  }

  if (ImGui::BeginTable("run", 2, ImGuiTableFlags_SizingFixedFit)) {
    tableRow("trace", run.encoding + ", " + number(run.file_bytes / 1e6, 3) + " MB, " +
                          std::to_string(run.records) + " records");
    tableRow("scene", h.scene_path + "  (hash " + h.scene_hash.substr(0, 8) + ")");
    if (const auto& end = run.end) {
      tableRow("samples", std::to_string(end->samples) + " (" +
                              std::to_string(end->invalid_samples) + " invalid) in " +
                              std::to_string(run.batches) + " batches");
      tableRow("queries", std::to_string(end->queries) + ", " +
                              std::to_string(end->refinement_steps) + " refinement steps");
      tableRow("checks", std::to_string(end->state_checks) + " states, " +
                             std::to_string(end->edge_checks) + " edges");
      tableRow("end", withTime(end->reason, end->wall_time));
    } else {
      tableRow("records", std::to_string(run.batches) + " batches, " + std::to_string(run.queries) +
                              " queries; no end record (cut short)");
    }
    if (run.first_solution) {
      tableRow("paths",
               "first " +
                   withTime(number(run.first_solution->cost), run.first_solution->wall_time) +
                   ", best " + number(run.last_solution->cost) + " (" +
                   std::to_string(run.solutions) + ")");
    } else {
      tableRow("paths", "none found");
    }
    ImGui::EndTable();
  }
  const std::string label = "parameters (" + std::to_string(h.parameters.size()) + ")";
  if (ImGui::TreeNode(label.c_str())) {
    if (ImGui::BeginTable("parameters", 2,
                          ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
      for (const auto& [name, value] : h.parameters) tableRow(name.c_str(), value);
      ImGui::EndTable();
    }
    ImGui::TreePop();
  }
}

}  // namespace fdit::viz
