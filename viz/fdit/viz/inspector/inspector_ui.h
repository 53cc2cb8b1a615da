#pragma once

// The inspector's windows, built into the current ImGui context once a frame (between
// ImGui::NewFrame and ImGui::Render): the slice view, the timeline below it and the panels
// beside it. The UI knows no window system or GPU; the front ends (offscreen_inspector.h, the
// fdit-inspect program) feed it input and draw what it builds.

#include <cstdint>
#include <memory>
#include <string>

#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/inspector_state.h"
#include "fdit/viz/slice/vec2.h"

namespace fdit::viz {

struct InspectorFonts;

// Where the windows go on a display of `width` x `height` (ImGui's units): the panel column
// at the right, the timeline under the view, the slice's page filling the view. Every side
// is a whole number of units.
struct InspectorLayout {
  Rect view, timeline, side;
  Rect view3d;  // with a 3D view: the right part of the view's area (zero width without)
};
InspectorLayout inspectorLayout(double width, double height, bool with_3d = false);

class DotLayers;
class View3d;

class InspectorUi {
 public:
  // `fonts` must outlive the UI.
  explicit InspectorUi(const InspectorFonts& fonts);
  ~InspectorUi();

  // One frame: draws `state` and applies what the keys and widgets ask for to it (a move the
  // trace cannot make leaves it as it was and says why in the timeline). Returns the layout.
  InspectorLayout draw(InspectorSession& session, InspectorState& state);
  // How many times the 3D view has rasterised its picture (it reuses it while nothing of it
  // changes): for benchmarks that must know which frames did.
  std::uint64_t view3dPictures() const;
  // How many times the slice view has rasterised a layer of sample dots (it reuses one while
  // the dots stay the same).
  std::uint64_t dotLayersRasterised() const;

  // Where the last frame drew the "copy" button of the `fdit render` line (ImGui's units;
  // empty when hidden): for a front end's tests, which press it as a user would.
  const Rect& copyButton() const { return copy_button_; }

 private:
  const InspectorFonts& fonts_;
  std::string status_;  // the last refusal or note, shown in the timeline
  int pick_rule_ = 0;   // the timeline's choice of --pick rule
  Rect copy_button_;
  // The 3D view's GL objects, made on its first frame in the context current then.
  std::unique_ptr<View3d> view3d_;
  // The slice view's sample dots as textures, made on its first frame in the context current
  // then.
  std::unique_ptr<DotLayers> dot_layers_;
};

}  // namespace fdit::viz
