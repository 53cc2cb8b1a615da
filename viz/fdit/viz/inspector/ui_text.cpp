#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {

std::string number(double value, int significant) {
  if (std::isinf(value)) return value > 0 ? "\xE2\x88\x9E" : "\xE2\x88\x92\xE2\x88\x9E";  // ∞
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", significant, value);
  return text;
}

std::string vectorText(const std::vector<double>& v, std::size_t shown) {
  std::string text = "(";
  for (std::size_t i = 0; i < v.size() && i < shown; ++i) {
    text += (i == 0 ? "" : ", ") + number(v[i], 3);
  }
  if (v.size() > shown) text += ", \xE2\x80\xA6 " + std::to_string(v.size()) + " values";  // …
  return text + ")";
}

void tableRow(const char* label, const std::string& value) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextDisabled("%s", label);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(value.c_str());
}

std::string axisName(const SliceFrame& frame, std::size_t axis) {
  return axis < frame.axis_names.size() ? frame.axis_names[axis] : "x" + std::to_string(axis);
}

std::string momentLine(const InspectorState& state, const SliceFrame& frame) {
  const char* dot = " \xC2\xB7 ";
  switch (state.moment.kind) {
    case Moment::Kind::kFinal:
      return "end of the run" + std::string(dot) + "batch " + std::to_string(frame.batch);
    case Moment::Kind::kBatch:
      return "after batch " + std::to_string(state.moment.batch);
    case Moment::Kind::kTime:
      return "t = " + number(state.moment.time) + " s";
    case Moment::Kind::kQuery:
      break;
  }
  if (!frame.query) return state.moment.describe();
  const trace::QueryEvent& q = *frame.query;
  std::string line = "query " + std::to_string(q.query) + dot + "vertex " +
                     std::to_string(q.vertex) + dot + "batch " + std::to_string(q.batch) + dot +
                     stepName(frame.step, q.steps.size());
  if (frame.step == q.chosen_step) line += " (chosen)";
  return line;
}

}  // namespace fdit::viz
