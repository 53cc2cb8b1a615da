#pragma once

// Hand-built frames for the slice figure's tests, its benchmark and for looking at: real
// scene geometry (the project's own generators), seeded uniform samples, and queries refined
// the way docs/design.md's "How the project reads the paper" (readings 2-5) describes. They are
// stand-ins until the planner writes traces, not the planner: nothing here is fast or general.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdit/viz/slice/slice_frame.h"

namespace fdit::viz::examples {

struct ExampleParams {
  std::size_t samples = 400;   // uniform samples besides start (id 0), goal (1), vertex (2)
  std::uint32_t k = 12;        // charge-set size of the query
  bool tree = false;           // shortest-path tree of the r-disc graph, its path, best cost
  bool query = true;           // a query at the vertex, with its refinement steps
  std::uint64_t seed = 0;      // of the samples; 0: the frame's default
  std::vector<double> vertex;  // where the query vertex (id 2) is; empty: the frame's default
};

// The paper's Fig. 3 setting: the 2D narrow corridor (walls 0.35-0.65, corridor 0.45-0.55),
// the query vertex (id 2) at (0.36, 0.5) just inside the corridor's mouth. With the default
// parameters its query takes three steps, Phi 4/12 -> 3/12 -> 1/12. `frame.step` is the last
// step; set it to show another.
SliceFrame corridorFrame(const ExampleParams& params = {});

// The dividing-walls problem in R^n with the query vertex (id 2) in front of the gap at
// x1 = 4/7, all other coordinates 0.5. In R^8 with 2000 samples its query takes two steps,
// Phi 3/12 -> 1/12.
SliceFrame dividingWallsFrame(std::size_t dimension, const ExampleParams& params);

}  // namespace fdit::viz::examples
