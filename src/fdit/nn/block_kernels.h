#pragma once

// Internal to PointIndex: the per-query distance kernels. Each computes, for the lanes of one
// block, the very operations of Metric::squaredDistance in the same order (metric.cpp), so a
// distance found here equals the reference bit for bit. Empty or removed lanes hold NaN
// coordinates; their distances are NaN and fail every `<=` test, which keeps the hot loops
// free of per-point checks.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "fdit/nn/block_layout.h"
#include "fdit/nn/metric.h"

namespace fdit::nn {

// Lanes a kernel sums at a time: few enough that the accumulators stay in registers while
// the axis loop runs (summing all kBlockLanes at once spills them to the stack every axis).
constexpr std::size_t kChunkLanes = 8;
static_assert(kBlockLanes % kChunkLanes == 0);

// Distance from q to [lo, hi] along one axis, without branches (which the CPU cannot predict
// here: a search tests every axis of two boxes per node). At most one term is nonzero, so
// the sum is exactly lo - q, q - hi or 0.
inline double gap(double q, double lo, double hi) {
  return std::max(lo - q, 0.0) + std::max(q - hi, 0.0);
}

template <Metric::Kind K>
class QueryKernel;

template <>
class QueryKernel<Metric::Kind::kEuclidean> {
 public:
  QueryKernel(const Metric&, const double* q, std::size_t n) : q_(q), n_(n) {}

  void distances(const double* block, double* out) const {
    for (std::size_t chunk = 0; chunk < kBlockLanes; chunk += kChunkLanes) {
      double acc[kChunkLanes] = {};
      for (std::size_t i = 0; i < n_; ++i) {
        const double qi = q_[i];
        const double* x = block + i * kBlockLanes + chunk;
        for (std::size_t j = 0; j < kChunkLanes; ++j) {
          const double d = x[j] - qi;
          acc[j] += d * d;
        }
      }
      for (std::size_t j = 0; j < kChunkLanes; ++j) out[chunk + j] = acc[j];
    }
  }

  // A lower bound on distances() for any point in the box [lo, hi]: the same sum with each
  // axis's difference replaced by the gap to the box, never larger, and IEEE rounding is
  // monotonic, so the bound holds for the computed values, not only the real ones.
  double lowerBound(const double* lo, const double* hi) const {
    double acc = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double g = gap(q_[i], lo[i], hi[i]);
      acc += g * g;
    }
    return acc;
  }

 private:
  const double* q_;
  std::size_t n_;
};

template <>
class QueryKernel<Metric::Kind::kAxisWeighted> {
 public:
  QueryKernel(const Metric& m, const double* q, std::size_t n)
      : q_(q), w_(m.inverseScales()), n_(n) {}

  void distances(const double* block, double* out) const {
    for (std::size_t chunk = 0; chunk < kBlockLanes; chunk += kChunkLanes) {
      double acc[kChunkLanes] = {};
      for (std::size_t i = 0; i < n_; ++i) {
        const double qi = q_[i];
        const double wi = w_[i];
        const double* x = block + i * kBlockLanes + chunk;
        for (std::size_t j = 0; j < kChunkLanes; ++j) {
          const double d = (x[j] - qi) * wi;
          acc[j] += d * d;
        }
      }
      for (std::size_t j = 0; j < kChunkLanes; ++j) out[chunk + j] = acc[j];
    }
  }

  // Exact for this metric: the k-d tree prunes with the weighted gap, no bounding factor.
  double lowerBound(const double* lo, const double* hi) const {
    double acc = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double g = gap(q_[i], lo[i], hi[i]) * w_[i];
      acc += g * g;
    }
    return acc;
  }

 private:
  const double* q_;
  const double* w_;
  std::size_t n_;
};

template <>
class QueryKernel<Metric::Kind::kOriented> {
 public:
  QueryKernel(const Metric& m, const double* q, std::size_t n)
      : q_(q),
        u_(m.direction()),
        n_(n),
        inverse_along_sq_(m.inverseAlongSquared()),
        inverse_across_sq_(m.inverseAcrossSquared()) {
    // Rounding allowances for lowerBound(). The computed spheroid distance of a point can fall
    // below its real value by a relative error of about n * eps * (upper/lower)^2 (the
    // perpendicular part is a difference): `shrink` covers that many times over. The bound's
    // own sums get an absolute allowance of `sum_error` times their magnitude.
    const double eps = std::numeric_limits<double>::epsilon();
    const double ratio = m.upperFactor() / m.lowerFactor();
    const double slack = 32.0 * static_cast<double>(n + 2) * eps * ratio * ratio;
    shrink_ = slack < 1 ? 1 - slack : 0;
    sum_error_ = 8.0 * static_cast<double>(n + 2) * eps;
  }

  void distances(const double* block, double* out) const {
    for (std::size_t chunk = 0; chunk < kBlockLanes; chunk += kChunkLanes) {
      double sum_sq[kChunkLanes] = {};
      double along[kChunkLanes] = {};
      for (std::size_t i = 0; i < n_; ++i) {
        const double qi = q_[i];
        const double ui = u_[i];
        const double* x = block + i * kBlockLanes + chunk;
        for (std::size_t j = 0; j < kChunkLanes; ++j) {
          const double d = x[j] - qi;
          sum_sq[j] += d * d;
          along[j] += ui * d;
        }
      }
      for (std::size_t j = 0; j < kChunkLanes; ++j) {
        const double t2 = along[j] * along[j];
        const double perpendicular = sum_sq[j] - t2;
        out[chunk + j] =
            t2 * inverse_along_sq_ + (perpendicular > 0 ? perpendicular : 0.0) * inverse_across_sq_;
      }
    }
  }

  // With w = x - q ranging over the box, s = |w|^2 >= m (the Euclidean gap) and t = u.w lies
  // in [t_lo, t_hi]. d^2 = s / across^2 + (1/along^2 - 1/across^2) t^2, so:
  // - elongated (along > across): d^2 >= max(m / along^2, m / across^2 - beta * max t^2),
  //   beta = 1/across^2 - 1/along^2; the second term is what prunes boxes off to the side;
  // - flattened (along < across): d^2 >= m / across^2 + (1/along^2 - 1/across^2) * min t^2.
  double lowerBound(const double* lo, const double* hi) const {
    double m = 0, t_lo = 0, t_hi = 0, t_size = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double g = gap(q_[i], lo[i], hi[i]);
      m += g * g;
      const double a = u_[i] * (lo[i] - q_[i]), b = u_[i] * (hi[i] - q_[i]);
      t_lo += std::min(a, b);
      t_hi += std::max(a, b);
      t_size += std::max(std::abs(a), std::abs(b));
    }
    // Widen [t_lo, t_hi] by its sums' rounding, so that it surely holds every t of the box.
    t_lo -= sum_error_ * t_size;
    t_hi += sum_error_ * t_size;
    double bound;
    if (inverse_along_sq_ < inverse_across_sq_) {
      const double beta = inverse_across_sq_ - inverse_along_sq_;
      const double t_max_sq = std::max(t_lo * t_lo, t_hi * t_hi);
      const double side = m * inverse_across_sq_ - beta * t_max_sq -
                          sum_error_ * (m * inverse_across_sq_ + beta * t_max_sq);
      bound = std::max(m * inverse_along_sq_, side);
    } else {
      const double t_min_sq = t_lo <= 0 && t_hi >= 0 ? 0 : std::min(t_lo * t_lo, t_hi * t_hi);
      bound = m * inverse_across_sq_ + (inverse_along_sq_ - inverse_across_sq_) * t_min_sq;
    }
    return bound * shrink_;
  }

 private:
  const double* q_;
  const double* u_;
  std::size_t n_;
  double inverse_along_sq_, inverse_across_sq_;
  double shrink_ = 0, sum_error_ = 0;
};

template <>
class QueryKernel<Metric::Kind::kPlanarArm> {
 public:
  // The query arm's joints are walked out once, with the operations squaredDistance uses.
  QueryKernel(const Metric& m, const double* q, std::size_t n) : w_(m.inverseScales()), n_(n) {
    double angle = 0, jx = 0, jy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      angle += q[i];
      jx += std::cos(angle);
      jy += std::sin(angle);
      joint_x_[i] = jx;
      joint_y_[i] = jy;
    }
  }

  void distances(const double* block, double* out) const {
    for (std::size_t chunk = 0; chunk < kBlockLanes; chunk += kChunkLanes) {
      double angle[kChunkLanes] = {}, jx[kChunkLanes] = {}, jy[kChunkLanes] = {};
      double sum[kChunkLanes] = {};
      for (std::size_t i = 0; i < n_; ++i) {
        const double* x = block + i * kBlockLanes + chunk;
        for (std::size_t j = 0; j < kChunkLanes; ++j) {
          angle[j] += x[j];
          jx[j] += std::cos(angle[j]);
          jy[j] += std::sin(angle[j]);
          const double gx = jx[j] - joint_x_[i], gy = jy[j] - joint_y_[i];
          sum[j] += w_[i] * std::sqrt(gx * gx + gy * gy);
        }
      }
      for (std::size_t j = 0; j < kChunkLanes; ++j) out[chunk + j] = sum[j] * sum[j];
    }
  }

  // No bound from a coordinate box (the distance is periodic in every coordinate): every
  // block is scanned.
  double lowerBound(const double*, const double*) const { return 0; }

 private:
  const double* w_;
  std::size_t n_;
  double joint_x_[kMaxDimension], joint_y_[kMaxDimension];
};

}  // namespace fdit::nn
