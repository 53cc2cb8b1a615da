#pragma once

// What the inspector shows, as one plain value: the moment of the run, the figure's layers,
// its slice axes and zoom. The command line fills it, the keys and widgets change it (through
// TraceNavigator for moves), and the tests set and read it without a window.

#include <cstddef>
#include <optional>
#include <utility>

#include "fdit/viz/replay/moment.h"
#include "fdit/viz/slice/figure_options.h"

namespace fdit::viz {

struct InspectorState {
  // kFinal, kBatch or kQuery (step: an index into the query's steps). TraceNavigator keeps it
  // to moments the trace has.
  Moment moment = Moment::final();
  Layers layers = inspectorLayers();
  std::optional<std::pair<std::size_t, std::size_t>> dims;  // default: the figure's choice
  Zoom zoom = Zoom::kBounds;
  // A window the pointer zoomed or dragged the plot to (plane coordinates); overrides zoom.
  std::optional<PlaneBox> window;
  double font_scale = 1;  // on top of what keeps a small view's text readable
  // A charge (index into the shown step's charges) to ring in the view: the one the pointer
  // is over in the charge table.
  std::optional<std::size_t> highlighted_charge;
  // For a robot trace, the query step in 3D beside the slice (arm3d/query_view.h), and where
  // the pointer has turned its camera: degrees about the tool point, and how far from it
  // relative to the framing distance.
  bool view3d = true;
  double orbit_azimuth = kOrbitAzimuth, orbit_elevation = kOrbitElevation, orbit_zoom = 1;
  static constexpr double kOrbitAzimuth = -62, kOrbitElevation = 24;  // render3d's oblique

  // The figure's layers as the inspector starts: the caption and the dimension bars are off,
  // the panels show those (and the slice gets the room); the rest as in `fdit render`.
  static Layers inspectorLayers();
};

// The figure options the state asks for on a page of `page` px (text made larger on a small
// page so it can be read in a window).
FigureOptions figureOptions(const InspectorState& state, PageSize page);

}  // namespace fdit::viz
