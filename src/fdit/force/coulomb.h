#pragma once

#include <cstddef>

#include "fdit/force/charge_set.h"

namespace fdit::force {

struct ForceOptions {
  // p in |F_i| = 1 / r_i^p. The paper's n-dimensional Coulomb law has p = n - 1; the
  // authors' public implementation uses p = 1.
  double falloff = 1;
  // When set (dimension() doubles), a unit pull toward this point joins the sum, as in the
  // authors' implementation. Same units as the charges (below), so the direction is exact.
  const double* goal = nullptr;
  // Scale the resultant (and the contributions and pull with it) to unit length.
  bool normalise = false;
};

struct ForceResult {
  // r_min, the smallest nonzero charge distance, which fixes the units; 0 when no charge
  // lies at r > 0.
  double nearest_distance = 0;
  std::size_t coincident = 0;  // charges at r = 0: they contribute nothing
  // |sum F_i| / sum |F_i| over the charges (goal pull excluded), in [0, 1]: 1 when all push
  // one way, near 0 when they cancel; 0 when no charge contributes.
  double coherence = 0;
  double normalisation = 1;  // the factor `normalise` applied (1 when off or F = 0)
};

// The resultant Coulomb force on x (Alg. 4): charge i at Euclidean distance r_i, unit vector
// r_hat_i = (x_i - x) / r_i, contributes F_i = s_i * r_hat_i / r_i^p.
//
// Units: r_i^p under- and overflows in R^16 (p = 15), so every term is multiplied by
// r_min^p: F_i * r_min^p = s_i * r_hat_i * (r_min / r_i)^p, which never exceeds 1. The
// resultant and contributions are therefore "in units where the nearest charge has magnitude
// 1"; their direction is that of the true force exactly. The goal pull is r_min^p times a
// unit vector (magnitude 1 when no charge is at r > 0; none when x is at the goal).
//
// Writes dimension() doubles to `resultant`, and, when given, count * dimension doubles of
// per-charge contributions (row-major, zero for a coincident charge) and dimension() of goal
// pull. Throws std::invalid_argument for a negative or non-finite falloff.
ForceResult coulombForce(const double* x, const ChargeSet& charges, const ForceOptions& options,
                         double* resultant, double* contributions = nullptr,
                         double* goal_pull = nullptr);

}  // namespace fdit::force
