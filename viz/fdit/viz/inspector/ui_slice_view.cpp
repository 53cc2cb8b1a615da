#include <imgui.h>

#include <cmath>
#include <stdexcept>

#include "fdit/viz/inspector/imgui_canvas.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/ui_parts.h"

namespace fdit::viz {
namespace {

ImVec2 screen(Vec2 origin, Vec2 page_px) {
  return {static_cast<float>(origin.x + page_px.x), static_cast<float>(origin.y + page_px.y)};
}

const FrameSample* sampleById(const SliceFrame& frame, trace::SampleId id) {
  for (const FrameSample& s : frame.samples) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

// The wheel zooms the plot about the pointer, a drag moves it, a double click goes back to
// the state's zoom.
void zoomAndPan(UiFrame& ui, const SliceFigure& figure, Vec2 origin) {
  const ImGuiIO& io = ImGui::GetIO();
  const Vec2 at{io.MousePos.x - origin.x, io.MousePos.y - origin.y};
  if (!ImGui::IsWindowHovered() || !figure.plot().contains(at)) return;
  if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    ui.next.window.reset();
    return;
  }
  PlaneBox w = figure.transform().window();
  if (io.MouseWheel != 0) {
    const Vec2 p = figure.transform().toPlane(at);
    const double f = std::pow(0.85, io.MouseWheel);
    w = {p + (w.lower - p) * f, p + (w.upper - p) * f};
    ui.next.window = w;
  } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2)) {
    const double scale = figure.transform().pixelsPerUnit();
    const Vec2 shift{-io.MouseDelta.x / scale, io.MouseDelta.y / scale};  // the plane's y is up
    ui.next.window = PlaneBox{w.lower + shift, w.upper + shift};
  }
}

// What is under the pointer: the plane point, and the nearest drawn sample within a few px.
void pointerReadout(const UiFrame& ui, const SliceFigure& figure, Vec2 origin) {
  const ImVec2 mouse = ImGui::GetMousePos();
  const Vec2 at{mouse.x - origin.x, mouse.y - origin.y};
  if (!ImGui::IsWindowHovered() || !figure.plot().contains(at)) return;
  const Vec2 plane = figure.transform().toPlane(at);
  const Slice& slice = figure.slice();
  const FrameSample* nearest = nullptr;
  double best = 8;  // px
  for (const FrameSample& s : ui.frame.samples) {
    const double d = (figure.toPixel(s.x) - at).length();
    if (d < best) {
      best = d;
      nearest = &s;
    }
  }
  ImGui::BeginTooltip();
  ImGui::Text("%s = %s   %s = %s", axisName(ui.frame, slice.axis_x).c_str(),
              number(plane.x).c_str(), axisName(ui.frame, slice.axis_y).c_str(),
              number(plane.y).c_str());
  if (nearest != nullptr) {
    ImGui::Separator();
    ImGui::Text("sample %u, %s", nearest->id,
                nearest->valid ? "valid (+)" : "invalid (\xE2\x88\x92)");
    ImGui::TextUnformatted(vectorText(nearest->x.vector(), 8).c_str());
    if (const trace::RefinementStep* step = ui.frame.currentStep()) {
      for (const trace::Charge& c : step->charges) {
        if (c.id != nearest->id) continue;
        ImGui::Text("a charge of this step: d = %s, d_v = %s", number(c.distance).c_str(),
                    number(c.metric_distance).c_str());
      }
    }
  }
  ImGui::EndTooltip();
}

}  // namespace

void drawSliceView(UiFrame& ui, const Rect& page) {
  ImDrawList* list = ImGui::GetWindowDrawList();
  const Vec2 origin{page.x, page.y};
  list->AddRectFilled(screen(origin, {0, 0}), screen(origin, {page.width, page.height}),
                      IM_COL32_WHITE);
  const SliceFigure* figure = nullptr;
  try {
    figure = &ui.session.figure(ui.shown, {page.width, page.height});
  } catch (const std::invalid_argument& e) {
    // A view too small to lay the figure out in, say: nothing to draw but the reason.
    list->AddText(screen(origin, {12, 12}), IM_COL32(120, 30, 30, 255), e.what());
    return;
  }
  ui.figure = figure;
  ImGuiCanvas canvas(list, ui.fonts, origin, ui.dot_layers);
  figure->draw(canvas);

  // The charge the pointer is on in the table, ringed so it can be found in the view.
  const trace::RefinementStep* step = ui.frame.currentStep();
  if (step != nullptr && ui.shown.highlighted_charge &&
      *ui.shown.highlighted_charge < step->charges.size()) {
    if (const auto* s = sampleById(ui.frame, step->charges[*ui.shown.highlighted_charge].id)) {
      const ImVec2 c = screen(origin, figure->toPixel(s->x));
      list->AddCircle(c, 11, IM_COL32(0, 0, 0, 255), 0, 3.5f);
      list->AddCircle(c, 11, IM_COL32(255, 170, 40, 255), 0, 2);
    }
  }

  zoomAndPan(ui, *figure, origin);
  pointerReadout(ui, *figure, origin);
}

}  // namespace fdit::viz
