#pragma once

#include <memory>

#include "fdit/viz/gallery/panel.h"

namespace fdit::viz::gallery {

// `kind: render3d`: the run's robot drawn in 3D by `fdit render3d TRACE` (the trace embeds
// the scene, so a panel needs only its run). Settings are render3d's options by their YAML
// names: config (start, goal, transition, path or sample), sample (the id, with config
// sample), along, solution, camera, frame, size, supersample, ghosts, and the switches
// highlight, grid and world (true by default).
std::unique_ptr<Panel> parseRender3dPanel(const PanelSource& source);

}  // namespace fdit::viz::gallery
