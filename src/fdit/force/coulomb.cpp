#include "fdit/force/coulomb.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdit::force {
namespace {

double distanceBetween(const double* a, const double* b, std::size_t n) {
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

double norm(const double* v, std::size_t n) {
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += v[i] * v[i];
  return std::sqrt(sum);
}

}  // namespace

ForceResult coulombForce(const double* x, const ChargeSet& charges, const ForceOptions& options,
                         double* resultant, double* contributions, double* goal_pull) {
  const double p = options.falloff;
  if (!(std::isfinite(p) && p >= 0)) {
    throw std::invalid_argument("force::coulombForce: falloff must be finite and >= 0");
  }
  const std::size_t n = charges.dimension;
  ForceResult result;
  double r_min = 0;
  for (std::size_t c = 0; c < charges.count; ++c) {
    const double r = distanceBetween(charges.positions + c * n, x, n);
    if (r > 0 && (r_min == 0 || r < r_min)) r_min = r;
  }
  result.nearest_distance = r_min;

  std::fill(resultant, resultant + n, 0.0);
  double magnitude_sum = 0;
  for (std::size_t c = 0; c < charges.count; ++c) {
    const double* xc = charges.positions + c * n;
    double* out = contributions ? contributions + c * n : nullptr;
    const double r = distanceBetween(xc, x, n);
    if (r == 0) {
      ++result.coincident;
      if (out) std::fill(out, out + n, 0.0);
      continue;
    }
    // (r_min / r)^p is at most 1; it may underflow to 0 for a far charge, which is then
    // negligible against the nearest one anyway.
    const double magnitude = std::pow(r_min / r, p);
    const double factor = (charges.signs[c] < 0 ? -magnitude : magnitude) / r;
    for (std::size_t i = 0; i < n; ++i) {
      const double component = (xc[i] - x[i]) * factor;
      resultant[i] += component;
      if (out) out[i] = component;
    }
    magnitude_sum += magnitude;
  }
  if (magnitude_sum > 0) result.coherence = std::min(1.0, norm(resultant, n) / magnitude_sum);

  if (goal_pull) std::fill(goal_pull, goal_pull + n, 0.0);
  if (options.goal) {
    const double to_goal = distanceBetween(options.goal, x, n);
    if (to_goal > 0) {
      // r_min^p in logs: the exponent is clamped so the pull stays finite (and then dominates
      // the charges, whose largest term is 1).
      const double pull =
          r_min > 0 ? std::exp(std::clamp(p * std::log(r_min), -745.0, 700.0)) : 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double component = (options.goal[i] - x[i]) / to_goal * pull;
        resultant[i] += component;
        if (goal_pull) goal_pull[i] = component;
      }
    }
  }

  if (options.normalise) {
    const double length = norm(resultant, n);
    if (length > 0) {
      result.normalisation = 1 / length;
      for (std::size_t i = 0; i < n; ++i) resultant[i] *= result.normalisation;
      if (contributions) {
        for (std::size_t i = 0; i < charges.count * n; ++i) {
          contributions[i] *= result.normalisation;
        }
      }
      if (goal_pull) {
        for (std::size_t i = 0; i < n; ++i) goal_pull[i] *= result.normalisation;
      }
    }
  }
  return result;
}

}  // namespace fdit::force
