#pragma once

// `fdit render3d TRACE --query N | --pick RULE`: a query's refinement steps drawn in 3D from the
// trace alone (arm3d/query_view.h, what each mark is), one PNG a step (--all-steps), the steps
// side by side over one legend (--row), or the one step. The moment is found as `fdit render`
// finds it (render/render_request.h), so both commands name the same query and step.

#include <optional>
#include <string>
#include <vector>

#include "fdit/viz/arm3d/query_view.h"
#include "fdit/viz/gl/camera.h"
#include "fdit/viz/osmesa/offscreen_view.h"
#include "fdit/viz/render/render_request.h"

namespace fdit::viz {

struct Query3dRequest {
  // trace, out, query or pick, step, all_steps, row, steps and title, as for `fdit render`;
  // the 2D figure options are not used.
  RenderRequest moment;
  // --steps by name, resolved against the query: a number, "ball" (0), "middle" (half way to
  // the chosen step), "chosen" or "last". Used when `moment.steps` is empty.
  std::vector<std::string> step_names;
  QueryViewOptions view;
  std::string camera = "oblique";  // a preset, orbit: or look: (arm3d/camera.h)
  // What the camera presets frame: "query" (the tool point, its charges and the force arrow;
  // for a row or --all-steps those of every step drawn, so the panels line up), "robot" or
  // "scene" (as render3d's configurations).
  std::string frame = "query";
  ViewSize size;  // the whole page; the picture is what caption, legend and bars leave
  bool caption = true;
};

struct Query3dResult {
  std::vector<std::string> files;
  std::vector<std::string> warnings;
  std::uint64_t query = 0;
  std::vector<std::size_t> steps;  // drawn, in order
  double render_ms = 0;            // building, rasterising and composing (not reading)
};

// UsageError for a request the trace cannot satisfy (no such query or step, not a robot trace),
// InputError for a bad trace.
Query3dResult renderQuery3d(const Query3dRequest& request);

// The step a name means for a query of `count` steps whose chosen one is `chosen`
// (UsageError for an unknown name or a number past the steps).
std::size_t resolveStepName(const std::string& name, std::size_t count, std::size_t chosen);

}  // namespace fdit::viz
