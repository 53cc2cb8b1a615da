#pragma once

// The ImGui context both front ends run the inspector in: made current on construction,
// with the inspector's theme and fonts and no imgui.ini (the layout follows the window).

#include "fdit/viz/common/palette.h"
#include "fdit/viz/inspector/inspector_fonts.h"

struct ImGuiContext;

namespace fdit::viz {

// Behind the panels and timeline: what a screenshot shows where no widget or text is.
inline constexpr Rgba kPanelBackground{0.145, 0.153, 0.169};

class InspectorContext {
 public:
  // `ui_size`: the panels' font size, px. The font atlas is built by the renderer.
  explicit InspectorContext(float ui_size = 15);
  ~InspectorContext();
  InspectorContext(const InspectorContext&) = delete;
  InspectorContext& operator=(const InspectorContext&) = delete;

  const InspectorFonts& fonts() const { return fonts_; }

 private:
  ImGuiContext* context_;
  InspectorFonts fonts_;
};

}  // namespace fdit::viz
