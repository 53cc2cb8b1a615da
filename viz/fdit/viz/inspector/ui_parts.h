#pragma once

// Internal to the inspector UI: the pieces each window is built from. Every piece reads the
// session and the state drawn this frame and writes what the user asks for into `next`.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/inspector_state.h"

namespace fdit::viz {

class DotLayers;
struct InspectorFonts;
struct Rect;

struct UiFrame {
  InspectorSession& session;
  const InspectorState& shown;  // what this frame draws
  InspectorState& next;         // what the next frame will
  const InspectorFonts& fonts;
  std::string& status;
  const SliceFrame& frame;  // the frame `shown` asks for
  DotLayers* dot_layers;    // the slice view's dot pictures, kept from frame to frame
  // Its figure as the view laid it out (nullptr until the view is drawn, or when it could
  // not be): which axes the slice shows when the state leaves them to the figure.
  const SliceFigure* figure = nullptr;
  // Where the view panel's "copy" button was drawn (empty when the panel is closed).
  Rect copy_button{};
};

// ui_slice_view.cpp: the figure on the page `page` (screen units), a pointer read-out and the
// highlighted charge; sets ui.figure.
void drawSliceView(UiFrame& ui, const Rect& page);
// ui_view3d.cpp: the shown query step in 3D (arm3d/query_view.h) with its caption, legend and
// bars, drawn with the GL scene renderer into a framebuffer of its own and shown as an image;
// the pointer turns (drag), zooms (wheel) and resets (double click) its camera. Its GL objects
// belong to the context current on its first draw.
class View3d {
 public:
  View3d();
  ~View3d();
  void draw(UiFrame& ui, const Rect& page);
  // How many times the 3D picture has been rasterised; a frame whose query, step, picture size
  // and camera are the last one's shows the texture again instead.
  std::uint64_t pictures() const { return pictures_; }

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
  std::uint64_t pictures_ = 0;
};

// ui_timeline.cpp: moment read-out, batch / query / step sliders and the move buttons; a
// narrow one puts the finders (refined, pick) on a row of their own.
void drawTimeline(UiFrame& ui, int& pick_rule, bool narrow);
bool timelineIsNarrow(double width);
// ui_run_panel.cpp: the header (planner, scene, seed, parameters) and the run's counters.
void drawRunPanel(UiFrame& ui);
// ui_query_panel.cpp: the shown query's numbers, its steps and the shown step's charges.
void drawQueryPanel(UiFrame& ui);
// ui_dimension_panel.cpp: for n > 2, per-axis bars of the step's ellipsoid and force.
void drawDimensionPanel(UiFrame& ui);
// ui_view_panel.cpp: layers, slice axes, zoom, and the `fdit render` line for the same figure.
void drawViewPanel(UiFrame& ui, const Rect& page);

// ui_text.cpp: numbers for the panels.
std::string number(double value, int significant = 4);
std::string vectorText(const std::vector<double>& v, std::size_t shown = 4);
// A label / value row of a two-column table opened by the caller.
void tableRow(const char* label, const std::string& value);
// The frame's name for an axis (a robot's joint), else "x" and its index.
std::string axisName(const SliceFrame& frame, std::size_t axis);
// The moment in a line: "query 23 · vertex 16 · batch 1 · step 8 of 0–8 (chosen)".
std::string momentLine(const InspectorState& state, const SliceFrame& frame);

}  // namespace fdit::viz
