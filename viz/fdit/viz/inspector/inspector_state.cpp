#include "fdit/viz/inspector/inspector_state.h"

#include <algorithm>

namespace fdit::viz {
namespace {

// The slice figure sizes its text for a page shown at a column's width, min(page) / 36 px at
// font scale 1; a small window seen at one pixel a pixel needs it larger to be read (ticks at
// 0.62 of it: 11 px or more).
constexpr double kLeastFont = 18;

}  // namespace

Layers InspectorState::inspectorLayers() {
  Layers layers;
  layers.caption = false;
  layers.dimension_bars = false;
  return layers;
}

FigureOptions figureOptions(const InspectorState& state, PageSize page) {
  FigureOptions options;
  options.page = page;
  options.axes = state.dims;
  options.zoom = state.zoom;
  options.window = state.window;
  options.layers = state.layers;
  const double font = std::min(page.width, page.height) / 36;
  options.font_scale = state.font_scale * std::max(1.0, kLeastFont / font);
  return options;
}

}  // namespace fdit::viz
