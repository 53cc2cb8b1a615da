#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "fdit/viz/slice/arrow_scale.h"
#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/slice_geometry.h"

namespace fdit::viz {

// Each layer of the slice figure can be switched off on its own.
struct Layers {
  bool obstacles = true;        // gray cross-sections of the boxes
  bool valid_samples = true;    // blue
  bool invalid_samples = true;  // red
  bool tree = true;             // forward tree, thin black
  bool path = true;             // current solution, magenta
  bool informed_set = true;     // dashed gray ellipse
  bool search_ellipse = true;   // the query step's ellipsoid, orange outline
  bool charges = true;          // a thin arrow per charge, its force on the query vertex
  bool resultant = true;        // the step's resultant force, green and thicker
  bool start_goal = true;       // markers
  bool axes = true;             // frame, ticks, axis names
  bool legend = true;           // the strip of symbols below the plot
  bool caption = true;          // k, negatives, positives, phi, step, batch
  bool dimension_bars = true;   // for n > 2: per-axis bars of the ellipsoid and the force
  bool measures = false;        // start and goal coordinates, wall thicknesses, gap widths
};

// What happens to samples (and tree edges) off the slab.
enum class OffSlab { kFade, kHide };
// Which part of the plane the plot shows by default: the bounds, a square around the query
// holding the shown step's ellipse and charges, or one holding those of all its steps (the
// same window for every step, so a progression's panels line up).
enum class Zoom { kBounds, kQuery, kSteps };

struct FigureOptions {
  PageSize page;                                            // px
  std::optional<std::pair<std::size_t, std::size_t>> axes;  // default: defaultAxes()
  std::optional<std::vector<double>> through;  // default: the query's vertex, else the start
  // Default: 5 % of the mean extent of the bounds. Irrelevant in R^2.
  std::optional<double> slab_half_width;
  OffSlab off_slab = OffSlab::kFade;
  Zoom zoom = Zoom::kBounds;
  std::optional<PlaneBox> window;  // explicit plot window in plane coordinates (overrides zoom)
  ArrowScaling arrow_scaling = ArrowScaling::kLogarithmic;
  // The log scale's range; default: as many whole decades as the charges' contributions span
  // (at least 1), so in R^16, where they span many, no arrow collapses to the floor.
  std::optional<double> arrow_decades;
  Layers layers;
  double font_scale = 1;  // 1: text sized for the page to be shown at a column's width
};

}  // namespace fdit::viz
