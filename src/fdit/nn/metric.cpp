#include "fdit/nn/metric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fdit::nn {
namespace {

void requireDimension(std::size_t dimension) {
  if (dimension < 1 || dimension > kMaxDimension) {
    throw std::invalid_argument("nn::Metric: dimension " + std::to_string(dimension) +
                                " is outside [1, " + std::to_string(kMaxDimension) + "]");
  }
}

void requireScale(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0)) {
    throw std::invalid_argument(std::string("nn::Metric: ") + what +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace

Metric::Metric(Kind kind, std::size_t dimension)
    : kind_(kind), dimension_(static_cast<std::uint32_t>(dimension)) {
  for (std::size_t i = 0; i < dimension; ++i) {
    inverse_scale_[i] = 1;
    direction_[i] = 0;
  }
}

Metric Metric::euclidean(std::size_t dimension) {
  requireDimension(dimension);
  return Metric(Kind::kEuclidean, dimension);
}

Metric Metric::axisWeighted(const double* v, std::size_t dimension) {
  requireDimension(dimension);
  Metric m(Kind::kAxisWeighted, dimension);
  double smallest = v[0], largest = v[0];
  for (std::size_t i = 0; i < dimension; ++i) {
    requireScale(v[i], "every axis scale v_i");
    m.inverse_scale_[i] = 1 / v[i];
    smallest = std::min(smallest, v[i]);
    largest = std::max(largest, v[i]);
  }
  m.lower_factor_ = 1 / largest;
  m.upper_factor_ = 1 / smallest;
  return m;
}

Metric Metric::oriented(const double* direction, std::size_t dimension, double along,
                        double across) {
  requireDimension(dimension);
  requireScale(along, "the semi-axis along the direction");
  requireScale(across, "the semi-axis across the direction");
  Metric m(Kind::kOriented, dimension);
  // Scale by the largest component first so that the norm cannot overflow or underflow.
  double largest = 0;
  for (std::size_t i = 0; i < dimension; ++i) {
    if (!std::isfinite(direction[i])) {
      throw std::invalid_argument("nn::Metric: the spheroid's direction is not finite");
    }
    largest = std::max(largest, std::abs(direction[i]));
  }
  if (largest == 0) throw std::invalid_argument("nn::Metric: the spheroid's direction is zero");
  double norm_sq = 0;
  for (std::size_t i = 0; i < dimension; ++i) {
    const double c = direction[i] / largest;
    norm_sq += c * c;
  }
  const double norm = std::sqrt(norm_sq);
  for (std::size_t i = 0; i < dimension; ++i) m.direction_[i] = direction[i] / largest / norm;
  m.inverse_along_sq_ = 1 / (along * along);
  m.inverse_across_sq_ = 1 / (across * across);
  m.lower_factor_ = 1 / std::max(along, across);
  m.upper_factor_ = 1 / std::min(along, across);
  return m;
}

Metric Metric::planarArm(const double* weights, std::size_t dimension) {
  requireDimension(dimension);
  Metric m(Kind::kPlanarArm, dimension);
  if (weights) {
    for (std::size_t i = 0; i < dimension; ++i) {
      requireScale(weights[i], "every link weight w_i");
      m.inverse_scale_[i] = weights[i];
    }
  }
  m.lower_factor_ = 0;
  m.upper_factor_ = std::numeric_limits<double>::infinity();
  return m;
}

// The reference arithmetic. QueryKernel (block_kernels.h) repeats these operations lane by
// lane in this order; this file is compiled without floating-point contraction so that
// neither side fuses a multiply-add the other does not.
double Metric::squaredDistance(const double* x, const double* y) const {
  const std::size_t n = dimension_;
  switch (kind_) {
    case Kind::kEuclidean: {
      double acc = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = x[i] - y[i];
        acc += d * d;
      }
      return acc;
    }
    case Kind::kAxisWeighted: {
      double acc = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = (x[i] - y[i]) * inverse_scale_[i];
        acc += d * d;
      }
      return acc;
    }
    case Kind::kOriented: {
      double sum_sq = 0, along = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = x[i] - y[i];
        sum_sq += d * d;
        along += direction_[i] * d;
      }
      const double t2 = along * along;
      const double perpendicular = sum_sq - t2;
      return t2 * inverse_along_sq_ +
             (perpendicular > 0 ? perpendicular : 0.0) * inverse_across_sq_;
    }
    case Kind::kPlanarArm: {
      // The sum of weighted joint gaps, squared so that it ranks like the other metrics'
      // values.
      double jx_x[kMaxDimension], jy_x[kMaxDimension], jx_y[kMaxDimension], jy_y[kMaxDimension];
      planarArmJoints(x, n, jx_x, jy_x);
      planarArmJoints(y, n, jx_y, jy_y);
      const double sum = planarArmSum(jx_x, jy_x, jx_y, jy_y, inverse_scale_, n);
      return sum * sum;
    }
  }
  return 0;
}

double Metric::distance(const double* x, const double* y) const {
  return std::sqrt(squaredDistance(x, y));
}

void planarArmJoints(const double* x, std::size_t n, double* jx, double* jy) {
  double angle = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    angle += x[i];
    cx += std::cos(angle);
    cy += std::sin(angle);
    jx[i] = cx;
    jy[i] = cy;
  }
}

double planarArmSum(const double* ax, const double* ay, const double* bx, const double* by,
                    const double* w, std::size_t n) {
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double gx = ax[i] - bx[i], gy = ay[i] - by[i];
    const double gap = std::sqrt(gx * gx + gy * gy);
    sum += w ? w[i] * gap : gap;
  }
  return sum;
}

}  // namespace fdit::nn
