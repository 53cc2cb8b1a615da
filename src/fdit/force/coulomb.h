#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdit/force/charge_set.h"

namespace fdit::force {

// Where the resultant is scaled to unit length.
// - kOff: never.
// - kAfterPull: the sum of the charges and the pull (in the charges' units, below).
// - kBeforePull: the charges' sum first, F / |F|; then a pull of length 1 joins it and that sum
//   is scaled to unit length again, so the charges together weigh as much as the pull (the
//   authors' implementation).
enum class Normalisation : std::uint8_t { kOff, kAfterPull, kBeforePull };

struct ForceOptions {
  // p in |F_i| = 1 / r_i^p. The paper's n-dimensional Coulomb law has p = n - 1; the
  // authors' public implementation uses p = 1.
  double falloff = 1;
  // When set (dimension() doubles), a pull toward this point joins the sum, as in the
  // authors' implementation: a unit vector times r_min^p (the charges' units, below, so the
  // direction is exact) or, with kBeforePull, of length 1.
  const double* goal = nullptr;
  // Scale the resultant (and the contributions and pull with it) to unit length.
  Normalisation normalise = Normalisation::kOff;
  // When set (one per charge), charge i's distance d_i in place of its Euclidean r_i in the
  // falloff: it contributes s_i * (x_i - x) / d_i / d_i^p, which is the law above when d is
  // Euclidean (the authors rank and weigh charges by a planar arm's distance, while the
  // vector stays the coordinate difference). Each d_i >= 0; 0 means coincident.
  const double* distances = nullptr;
};

struct ForceResult {
  // r_min, the smallest nonzero charge distance, which fixes the units; 0 when no charge
  // lies at r > 0.
  double nearest_distance = 0;
  std::size_t coincident = 0;  // charges at r = 0: they contribute nothing
  // |sum F_i| / sum |F_i| over the charges (goal pull excluded), in [0, 1]: 1 when all push
  // one way, near 0 when they cancel; 0 when no charge contributes.
  double coherence = 0;
  // The factor normalisation applied to the charges' contributions (1 when off or F = 0).
  double normalisation = 1;
};

// The resultant Coulomb force on x (Alg. 4): charge i at Euclidean distance r_i, unit vector
// r_hat_i = (x_i - x) / r_i, contributes F_i = s_i * r_hat_i / r_i^p.
//
// Units: r_i^p under- and overflows in R^16 (p = 15), so every term is multiplied by
// r_min^p: F_i * r_min^p = s_i * r_hat_i * (r_min / r_i)^p, which never exceeds 1. The
// resultant and contributions are therefore "in units where the nearest charge has magnitude
// 1"; their direction is that of the true force exactly. The goal pull is r_min^p times a
// unit vector (magnitude 1 when no charge is at r > 0; none when x is at the goal). With
// Normalisation::kBeforePull the charges' sum is first scaled to length 1 and the pull is a
// unit vector; a zero sum stays zero (then only the pull is left).
//
// Writes dimension() doubles to `resultant`, and, when given, count * dimension doubles of
// per-charge contributions (row-major, zero for a coincident charge) and dimension() of goal
// pull. Throws std::invalid_argument for a negative or non-finite falloff.
ForceResult coulombForce(const double* x, const ChargeSet& charges, const ForceOptions& options,
                         double* resultant, double* contributions = nullptr,
                         double* goal_pull = nullptr);

// One charge as the law uses it, for a caller that keeps these from one call to the next (the
// planner's refinement steps share most of their charges): its offset x_c - x, its Euclidean
// distance |x_c - x|, the distance of the falloff (the same, or the caller's as with
// ForceOptions::distances), and its sign.
struct ChargeTerm {
  const double* offset = nullptr;  // dimension doubles
  double distance = 0;
  double falloff_distance = 0;
  bool given_falloff = false;  // falloff_distance is the caller's, not `distance`
  std::int8_t sign = 1;
  // When set: {r_min, (r_min / r)^p} of the last call that used it; the power is computed
  // again only when r_min differs.
  double* power_memo = nullptr;
};

// The same law on prepared charges, with the same operations in the same order: for equal
// inputs the result is coulombForce's bit for bit. `options.distances` is not read (the terms
// carry their falloff distances).
ForceResult coulombForceOfTerms(const double* x, std::size_t dimension, const ChargeTerm* charges,
                                std::size_t count, const ForceOptions& options, double* resultant,
                                double* contributions = nullptr, double* goal_pull = nullptr);

}  // namespace fdit::force
