#include "fdit/force/search_shape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdit::force {
namespace {

void requireFloor(double v_min, const char* who) {
  if (!(v_min > 0 && v_min <= 1)) {
    throw std::invalid_argument(std::string(who) + ": v_min must be in (0, 1]");
  }
}

// max_i |F_i|, checking that the force is finite.
double largestComponent(const double* force, std::size_t n, const char* who) {
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(force[i])) {
      throw std::invalid_argument(std::string(who) + ": the force is not finite");
    }
    largest = std::max(largest, std::abs(force[i]));
  }
  return largest;
}

}  // namespace

void axisScales(const double* force, std::size_t n, double v_min, double* v) {
  requireFloor(v_min, "force::axisScales");
  const double largest = largestComponent(force, n, "force::axisScales");
  if (largest == 0) {
    std::fill(v, v + n, 1.0);
    return;
  }
  double log_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = std::max(std::abs(force[i]) / largest, v_min);
    log_sum += std::log(v[i]);
  }
  const double log_mean = log_sum / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::exp(std::log(v[i]) - log_mean);
}

Spheroid orientedSpheroid(const double* force, std::size_t n, double coherence, double v_min,
                          double* direction) {
  requireFloor(v_min, "force::orientedSpheroid");
  if (!(coherence >= 0 && coherence <= 1)) {
    throw std::invalid_argument("force::orientedSpheroid: coherence must be in [0, 1]");
  }
  const double largest = largestComponent(force, n, "force::orientedSpheroid");
  std::fill(direction, direction + n, 0.0);
  if (largest == 0) {
    direction[0] = 1;
    return Spheroid{};
  }
  double norm_sq = 0;  // of F / largest, which cannot overflow or underflow
  for (std::size_t i = 0; i < n; ++i) norm_sq += (force[i] / largest) * (force[i] / largest);
  const double norm = std::sqrt(norm_sq);
  for (std::size_t i = 0; i < n; ++i) direction[i] = force[i] / largest / norm;

  const double ratio = 1 / std::max(v_min, 1 - coherence);
  Spheroid s;
  s.across = std::pow(ratio, -1.0 / static_cast<double>(n));
  s.along = ratio * s.across;
  return s;
}

}  // namespace fdit::force
