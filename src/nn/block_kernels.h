#pragma once

// Internal to PointIndex: the per-query distance kernels. Each computes, for the lanes of one
// block, the very operations of Metric::squaredDistance in the same order (metric.cpp), so a
// distance found here equals the reference bit for bit. Empty or removed lanes hold NaN
// coordinates; their distances are NaN and fail every `<=` test, which keeps the hot loops
// free of per-point checks.

#include <algorithm>
#include <cstddef>
#include <limits>

#include "nn/block_layout.h"
#include "nn/metric.h"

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
      : euclidean_(m, q, n),
        q_(q),
        u_(m.direction()),
        n_(n),
        inverse_along_sq_(m.inverseAlongSquared()),
        inverse_across_sq_(m.inverseAcrossSquared()) {
    // The box bound is lowerFactor^2 * (Euclidean gap)^2. The computed spheroid distance can
    // fall below its real value by a relative error of about n * eps * (upper/lower)^2 (the
    // perpendicular part is a difference); shrink the bound by far more than that.
    const double ratio = m.upperFactor() / m.lowerFactor();
    const double slack =
        16.0 * static_cast<double>(n + 2) * std::numeric_limits<double>::epsilon() * ratio * ratio;
    bound_factor_ = slack < 1 ? m.lowerFactor() * m.lowerFactor() * (1 - slack) : 0;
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

  double lowerBound(const double* lo, const double* hi) const {
    return bound_factor_ * euclidean_.lowerBound(lo, hi);
  }

 private:
  QueryKernel<Metric::Kind::kEuclidean> euclidean_;
  const double* q_;
  const double* u_;
  std::size_t n_;
  double inverse_along_sq_, inverse_across_sq_;
  double bound_factor_ = 0;
};

}  // namespace fdit::nn
