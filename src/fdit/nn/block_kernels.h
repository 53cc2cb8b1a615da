#pragma once

// Internal to PointIndex: the per-query distance kernels. Each computes, for the lanes of one
// block, the very operations of Metric::squaredDistance in the same order (metric.cpp), so a
// distance found here equals the reference bit for bit. Empty or removed lanes hold NaN
// coordinates; their distances are NaN and fail every `<=` test, which keeps the hot loops
// free of per-point checks.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "fdit/nn/block_layout.h"
#include "fdit/nn/metric.h"
#include "fdit/nn/prefilter.h"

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
  // The query arm's joints are walked out once (planarArmJoints); a block's come from the
  // store's joint copy (PointBlocks::armBlock), so a distance is square roots and sums only.
  QueryKernel(const Metric& m, const double* q, std::size_t n) : w_(m.inverseScales()), n_(n) {
    planarArmJoints(q, n, joint_x_, joint_y_);
  }

  // `joints`: PointBlocks::armBlock(b). planarArmSum's operations, lane by lane.
  void distances(const double* joints, double* out) const {
    for (std::size_t chunk = 0; chunk < kBlockLanes; chunk += kChunkLanes) {
      double sum[kChunkLanes] = {};
      for (std::size_t i = 0; i < n_; ++i) {
        const double* jx = joints + 2 * i * kBlockLanes + chunk;
        const double* jy = jx + kBlockLanes;
        for (std::size_t j = 0; j < kChunkLanes; ++j) {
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

// A float pass that rules out, block by block, the points that surely lie beyond a bound, so
// that only the others get their exact distance (the Euclidean and the axis-weighted metric).
// It reads the blocks' float copy (point_blocks.h), all 32 lanes at once, and sums the axes
// heaviest weight first, stopping once every lane is past the threshold: under an elongated
// metric a far point is past it after a few axes. The exact distance of a lane it keeps is
// computed as QueryKernel computes it, so results stay bit for bit those of
// Metric::squaredDistance; the pass only decides which lanes to compute (prefilter.h has the
// pass itself, for the widest vectors the CPU has).
//
// Why it never rules out a point within the bound B. With u = 2^-24, the float copies of a
// coordinate and of the query are each within u * M of the doubles (M: the largest magnitude
// of any coordinate), and their difference rounds once more, so each axis's float difference
// is within e = 4 u M (1 + u) of the exact one. By the triangle inequality in the weighted norm,
// sqrt(S) <= (1 + u) sqrt(A) + e |w|, where S is the real value of the float terms and A the
// exact distance; the float sum of n non-negative terms with two roundings each is within a
// factor (1 + (n + 2) u (1 + ...)) of S, in any order and at every prefix (the prefixes of a
// sum of non-negative terms only grow). A point with exact distance <= B therefore has every
// partial float sum <= T = (1 + g)((1 + u) sqrt(B (1 + 1e-14)) + e |w|)^2, g = 4 (n + 4) u: the
// pass rules a lane out only above T (NaN lanes, empty or removed, count as above).
template <Metric::Kind K>
class PrefilterKernel {
  static_assert(K == Metric::Kind::kEuclidean || K == Metric::Kind::kAxisWeighted);

 public:
  // `largest_magnitude`: of the points' coordinates (PointBlocks::largestMagnitude()).
  PrefilterKernel(const Metric& m, const double* q, std::size_t n, double largest_magnitude)
      : candidates_(prefilterPass()), qd_(q), wd_(m.inverseScales()) {
    double magnitude = largest_magnitude;
    double weight_norm_sq = 0;
    axes_.n = n;
    axes_.weighted = K == Metric::Kind::kAxisWeighted;
    for (std::size_t i = 0; i < n; ++i) {
      magnitude = std::max(magnitude, std::abs(q[i]));
      q_[i] = static_cast<float>(q[i]);
      const double w = axes_.weighted ? m.inverseScales()[i] : 1.0;
      w_[i] = static_cast<float>(w);
      weight_norm_sq += static_cast<double>(w_[i]) * w_[i];
      order_[i] = static_cast<std::uint8_t>(i);
    }
    usable_ = magnitude < 1e30 && weight_norm_sq < 1e30;
    if (axes_.weighted) {  // insertion sort: n is small, and most calls are n <= 16
      for (std::size_t i = 1; i < n; ++i) {
        const std::uint8_t a = order_[i];
        std::size_t j = i;
        for (; j > 0 && w_[order_[j - 1]] < w_[a]; --j) order_[j] = order_[j - 1];
        order_[j] = a;
      }
    }
    axes_.q = q_;
    axes_.w = w_;
    axes_.order = order_;
    const double u = std::ldexp(1.0, -24);
    error_ = 4 * u * magnitude * (1 + u) * std::sqrt(weight_norm_sq) * (1 + 4 * u);
    growth_ = 1 + 4 * static_cast<double>(n + 4) * u;
  }

  // False when the magnitudes leave float's range: then only the exact path is right.
  bool usable() const { return usable_; }

  // The float threshold T for an exact squared bound B (above).
  float threshold(double squared_bound) const {
    const double u = std::ldexp(1.0, -24);
    const double root = (1 + u) * std::sqrt(squared_bound * (1 + 1e-14)) + error_;
    const double t = growth_ * root * root;
    if (!(t < static_cast<double>(std::numeric_limits<float>::max()))) {
      return std::numeric_limits<float>::infinity();
    }
    return std::nextafter(static_cast<float>(t), std::numeric_limits<float>::infinity());
  }

  // Bit j set: lane j of the block may lie within the threshold.
  std::uint32_t candidates(const float* block, float threshold) const {
    return candidates_(block, axes_, threshold);
  }

  // The exact squared distances of `count` lanes of a block, each with QueryKernel's
  // operations in its order; four lanes at a time, so that four sums are in flight.
  void exactLanes(const double* block, const std::uint8_t* lanes, std::size_t count,
                  double* out) const {
    const std::size_t n = axes_.n;
    std::size_t c = 0;
    for (; c + 4 <= count; c += 4) {
      double acc[4] = {};
      for (std::size_t i = 0; i < n; ++i) {
        const double* row = block + i * kBlockLanes;
        for (std::size_t l = 0; l < 4; ++l) {
          double d = row[lanes[c + l]] - qd_[i];
          if constexpr (K == Metric::Kind::kAxisWeighted) d = d * wd_[i];
          acc[l] += d * d;
        }
      }
      for (std::size_t l = 0; l < 4; ++l) out[c + l] = acc[l];
    }
    for (; c < count; ++c) {
      double acc = 0;
      for (std::size_t i = 0; i < n; ++i) {
        double d = block[i * kBlockLanes + lanes[c]] - qd_[i];
        if constexpr (K == Metric::Kind::kAxisWeighted) d = d * wd_[i];
        acc += d * d;
      }
      out[c] = acc;
    }
  }

 private:
  PrefilterPass candidates_;
  PrefilterAxes axes_;
  bool usable_ = false;
  double error_ = 0, growth_ = 1;
  float q_[kMaxDimension], w_[kMaxDimension];
  std::uint8_t order_[kMaxDimension];
  const double* qd_;  // the query and the weights as the exact distance uses them
  const double* wd_;
};

}  // namespace fdit::nn
