#include "fdit/force/coulomb.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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

void scale(double* v, std::size_t count, double factor) {
  if (v) {
    for (std::size_t i = 0; i < count; ++i) v[i] *= factor;
  }
}

}  // namespace

ForceResult coulombForce(const double* x, const ChargeSet& charges, const ForceOptions& options,
                         double* resultant, double* contributions, double* goal_pull) {
  const std::size_t n = charges.dimension;
  std::vector<double> offsets(charges.count * n);
  std::vector<ChargeTerm> terms(charges.count);
  for (std::size_t c = 0; c < charges.count; ++c) {
    const double* xc = charges.positions + c * n;
    double* offset = offsets.data() + c * n;
    for (std::size_t i = 0; i < n; ++i) offset[i] = xc[i] - x[i];
    ChargeTerm& t = terms[c];
    t.offset = offset;
    t.distance = norm(offset, n);
    t.given_falloff = options.distances != nullptr;
    t.falloff_distance = t.given_falloff ? options.distances[c] : t.distance;
    t.sign = charges.signs[c];
  }
  return coulombForceOfTerms(x, n, terms.data(), terms.size(), options, resultant, contributions,
                             goal_pull);
}

ForceResult coulombForceOfTerms(const double* x, std::size_t n, const ChargeTerm* charges,
                                std::size_t count, const ForceOptions& options, double* resultant,
                                double* contributions, double* goal_pull) {
  const double p = options.falloff;
  if (!(std::isfinite(p) && p >= 0)) {
    throw std::invalid_argument("force::coulombForce: falloff must be finite and >= 0");
  }
  ForceResult result;
  double r_min = 0;
  for (std::size_t c = 0; c < count; ++c) {
    const double r = charges[c].falloff_distance;
    if (r > 0 && (r_min == 0 || r < r_min)) r_min = r;
  }
  result.nearest_distance = r_min;

  std::fill(resultant, resultant + n, 0.0);
  double magnitude_sum = 0;
  for (std::size_t c = 0; c < count; ++c) {
    const ChargeTerm& charge = charges[c];
    double* out = contributions ? contributions + c * n : nullptr;
    const double r = charge.falloff_distance;
    if (r == 0) {
      ++result.coincident;
      if (out) std::fill(out, out + n, 0.0);
      continue;
    }
    // (r_min / r)^p is at most 1; it may underflow to 0 for a far charge, which is then
    // negligible against the nearest one anyway.
    double magnitude;
    if (charge.power_memo && charge.power_memo[0] == r_min) {
      magnitude = charge.power_memo[1];
    } else {
      magnitude = std::pow(r_min / r, p);
      if (charge.power_memo) {
        charge.power_memo[0] = r_min;
        charge.power_memo[1] = magnitude;
      }
    }
    const double factor = (charge.sign < 0 ? -magnitude : magnitude) / r;
    for (std::size_t i = 0; i < n; ++i) {
      const double component = charge.offset[i] * factor;
      resultant[i] += component;
      if (out) out[i] = component;
    }
    // |F_c|: the magnitude itself when r is Euclidean (the direction is a unit vector).
    magnitude_sum += charge.given_falloff ? magnitude * charge.distance / r : magnitude;
  }
  if (magnitude_sum > 0) result.coherence = std::min(1.0, norm(resultant, n) / magnitude_sum);

  const bool before_pull = options.normalise == Normalisation::kBeforePull;
  if (before_pull) {
    const double length = norm(resultant, n);
    if (length > 0) {
      result.normalisation = 1 / length;
      scale(resultant, n, result.normalisation);
      scale(contributions, count * n, result.normalisation);
    }
  }

  if (goal_pull) std::fill(goal_pull, goal_pull + n, 0.0);
  if (options.goal) {
    const double to_goal = distanceBetween(options.goal, x, n);
    if (to_goal > 0) {
      // r_min^p in logs: the exponent is clamped so the pull stays finite (and then dominates
      // the charges, whose largest term is 1). Of length 1 against the unit charge sum.
      const double pull = before_pull || r_min == 0
                              ? 1.0
                              : std::exp(std::clamp(p * std::log(r_min), -745.0, 700.0));
      for (std::size_t i = 0; i < n; ++i) {
        const double component = (options.goal[i] - x[i]) / to_goal * pull;
        resultant[i] += component;
        if (goal_pull) goal_pull[i] = component;
      }
    }
  }

  if (options.normalise != Normalisation::kOff) {
    const double length = norm(resultant, n);
    if (length > 0) {
      const double factor = 1 / length;
      result.normalisation *= factor;
      scale(resultant, n, factor);
      scale(contributions, count * n, factor);
      scale(goal_pull, n, factor);
    }
  }
  return result;
}

}  // namespace fdit::force
