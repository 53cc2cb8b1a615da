#pragma once

#include <memory>

#include "fdit/viz/gallery/panel.h"

namespace fdit::viz::gallery {

// `kind: slice` (the default): a 2D slice of the run drawn by `fdit render`. Its settings are
// render's options by their YAML names (query, step, pick, batch, time, final, dims, through,
// slab, off_slab, zoom, window, arrows, arrow_decades, layers, size, font_scale, dpi,
// title) and `format` (png, svg or a list of both).
std::unique_ptr<Panel> parseSlicePanel(const PanelSource& source);

}  // namespace fdit::viz::gallery
