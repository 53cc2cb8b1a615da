#pragma once

// Bars per axis of R^n under a figure: the search ellipsoid's extent and the resultant force's
// components, one bar an axis. The 2D slice figure draws them under its plot (the slice's two
// axes emphasised), the 3D view under its picture (one bar a joint).

#include <string>
#include <vector>

#include "fdit/trace/records/events.h"
#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/slice_geometry.h"

namespace fdit::viz {

struct BarPanel {
  std::string title;
  std::vector<double> values;  // in [-1, 1]; `signed_bars` puts 0 mid-height
  bool signed_bars = false;
  Rgba colour;
};

// The ellipsoid's half extent along each axis, over the widest; titled with that maximum.
BarPanel searchExtentBars(const Ellipsoid& search, const trace::Ellipsoid& record);
// The resultant's components over the largest |F_i| (an empty panel for an empty vector).
BarPanel resultantBars(const std::vector<double>& resultant);

struct BarSizes {
  double font = 12;       // the figure's base size: spacing derives from it
  double title_text = 7;  // a panel's title
  double label_text = 6;  // the axis numbers under the bars
};

// The panels side by side in `block`, with `font` gaps between them; axes in `emphasised` drawn
// dark-rimmed and always labelled.
void drawBarPanels(Canvas& canvas, const Rect& block, const std::vector<BarPanel>& panels,
                   const BarSizes& sizes, const std::vector<std::size_t>& emphasised = {});

}  // namespace fdit::viz
