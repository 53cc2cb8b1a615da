#pragma once

// Small hand-built frames whose every position the tests know.

#include "fdit/viz/slice/figure_options.h"
#include "fdit/viz/slice/slice_frame.h"

namespace fdit::viz::test {

// The 2D corridor (walls x 0.35-0.65, gap y 0.45-0.55), start (0.1, 0.15), goal (0.9, 0.85):
//   id 0 start, 1 goal, 2 the query vertex (0.3, 0.5), 20 valid (0.15, 0.8),
//   21 invalid (0.5, 0.9), 22 valid (0.8, 0.3), 23 valid (0.5, 0.5) in the corridor,
//   10-14 valid and 15-16 invalid charges around the vertex.
// Tree: 0-20, 0-2, 2-23, 23-1. Path 0, 2, 23, 1. One query step, axis model v = (1.5, 1/1.5),
// radius 0.13, forces by Coulomb's law in 2D (nearest = 1).
SliceFrame knownCorridor();
inline constexpr std::size_t kValidCharges = 5, kInvalidCharges = 2;

// The same query with an oriented spheroid: axis at `angle` (radians, in the plane),
// semi-axes 0.15 along and 0.05 across.
SliceFrame knownOrientedQuery(double angle);

// R^3, slice (0, 1) through z = 0.5 with slab 0.05: sample 3 at (0.3, 0.3, 0.52) is on it,
// sample 4 at (0.7, 0.7, 0.9) is off it (both valid), sample 5 at (0.7, 0.3, 0.1) invalid, off.
SliceFrame knownSlab();
// knownSlab's slice: through (0.5, 0.5, 0.5), slab half-width 0.05.
FigureOptions knownSlabOptions();

// Recomputes a step's charges' forces and resultant (Coulomb, distances over the nearest) and
// counts, from the samples they name.
void fillForces(const SliceFrame& frame, trace::RefinementStep& step);

}  // namespace fdit::viz::test
