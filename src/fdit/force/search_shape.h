#pragma once

#include <cstddef>

namespace fdit::force {

// The paper's axis scales from a force (docs/design.md, reading 3): v_i = max(|F_i| / max_j |F_j|,
// v_min), then divided by their geometric mean so that prod v_i = 1 (the ellipsoid keeps the
// ball's volume; done in logs, a product of 16 small numbers underflows). F = 0 gives v = 1.
// After the rescaling min v / max v >= v_min still holds. Writes n doubles to `v`. Throws
// std::invalid_argument for v_min outside (0, 1] or a non-finite force.
void axisScales(const double* force, std::size_t n, double v_min, double* v);

// A spheroid shaped by a force (this project's own reading, not the paper's): the long axis
// points along F, and the more the contributions agree the longer it gets:
//   along / across = 1 / max(v_min, 1 - coherence),   coherence = |sum F_i| / sum |F_i|,
// with the ball's volume kept, along * across^(n-1) = 1. Coherence 0 (or F = 0) is the ball;
// coherence 1 gives the longest spheroid the floor allows, 1 / v_min.
struct Spheroid {
  double along = 1;   // semi-axis on the direction
  double across = 1;  // semi-axis in every perpendicular direction
};

// Writes the unit direction F / |F| to `direction` (n doubles; e_0 when F = 0). Throws
// std::invalid_argument for v_min outside (0, 1], coherence outside [0, 1] or a non-finite
// force.
Spheroid orientedSpheroid(const double* force, std::size_t n, double coherence, double v_min,
                          double* direction);

}  // namespace fdit::force
