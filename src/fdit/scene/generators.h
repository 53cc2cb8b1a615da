#pragma once

#include <cstdint>
#include <vector>

#include "fdit/scene/scene.h"

namespace fdit::scene {

// The PDT dividing-walls geometry in [0,1]^n (n >= 2): three walls across axis 0 at
// x0 = 0.25, 0.5, 0.75 (thickness 0.05, 0.10, 0.05), cut by six gaps centred at x1 = i/7 with
// widths 0.05, 0.03, 0.01, 0.01, 0.03, 0.05. Every box spans all other axes fully.
std::vector<validity::Box> dividingWalls(std::size_t dimension);

struct RandomRectanglesParams {
  std::size_t dimension = 2;
  int count = 35;
  double min_side = 0.1;
  double max_side = 0.2;
  std::uint64_t seed = 1;
};

// `count` boxes in [0,1]^n with sides uniform in [min_side, max_side] and centres uniform in
// [0,1] along axes 0 and 1; they span every other axis. A box covering the start or the goal
// is redrawn, and so is the whole instance when start and goal end up disconnected.
// Deterministic for a seed on every platform. Throws std::runtime_error if no connected
// instance is found after many redraws (impossible parameters).
std::vector<validity::Box> randomRectangles(const RandomRectanglesParams& params,
                                            const std::vector<double>& start,
                                            const std::vector<double>& goal);

struct CorridorParams {
  double wall_lower = 0.4;  // the walls' extent along axis 0
  double wall_upper = 0.6;
  double corridor_centre = 0.5;  // the corridor's centre and width along axis 1
  double corridor_width = 0.1;
};

// Two wall blocks in [0,1]^2 that leave one straight corridor along axis 0 between them.
std::vector<validity::Box> corridorWalls(const CorridorParams& params);

// True when start and goal lie in one connected free region of the projection onto axes 0
// and 1, for boxes that span every other axis. Conservative: it rasterises at `cell` and
// treats any cell a box touches as blocked.
bool connectedInPlane(const std::vector<validity::Box>& boxes, const std::vector<double>& start,
                      const std::vector<double>& goal, double cell = 0.002);

}  // namespace fdit::scene
