#pragma once

// The inspector drawn without a display: an OSMesa framebuffer, the inspector's ImGui
// context and our GL 3 renderer. What `fdit inspect --screenshot` and the tests use.

#include <functional>
#include <memory>
#include <vector>

#include "fdit/viz/common/rgb_image.h"
#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/inspector_state.h"
#include "fdit/viz/inspector/inspector_ui.h"

struct ImGuiIO;

namespace fdit::viz {

struct InspectorScreenshot {
  RgbImage image;             // rows top down
  InspectorLayout layout;     // where the view, timeline and panels are in it
  double setup_ms = 0;        // context, font atlas, shaders
  double first_frame_ms = 0;  // the first frame (replays the moment, lays the figure out)
  double frame_ms = 0;        // mean of the frames after it
  // Per frame, the first included: its time, and whether the 3D view rasterised its picture
  // anew in it (rather than showing the last one again).
  std::vector<double> frames_ms;
  std::vector<bool> redrew_3d;
};

class OffscreenInspector {
 public:
  // std::runtime_error when OSMesa cannot make a GL 3.3 context of that size.
  OffscreenInspector(int width, int height);
  ~OffscreenInspector();
  OffscreenInspector(const OffscreenInspector&) = delete;
  OffscreenInspector& operator=(const OffscreenInspector&) = delete;

  const InspectorFonts& fonts() const;

  // What a frame's input is, set before it starts: the pointer (away by default), buttons,
  // wheel, and keys, whose index is their ImGuiKey (io.KeysDown[ImGuiKey_RightArrow]).
  using Input = std::function<void(ImGuiIO& io, int frame)>;

  // Runs `frames` frames of the UI (at least 2: auto-sized parts of ImGui settle in the
  // second) on `state` and reads the last one back. The state is left as the UI left it.
  InspectorScreenshot capture(InspectorSession& session, InspectorState& state, int frames = 3,
                              const Input& input = {});

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
  double setup_ms_ = 0;
};

}  // namespace fdit::viz
