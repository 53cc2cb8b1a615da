#pragma once

#include <cstddef>
#include <cstdint>

namespace fdit::nn {

// Largest dimension a Metric (and so a PointIndex) takes. The metric keeps its per-axis
// numbers inline so that building one per query allocates nothing; the paper's problems go
// up to R^16 and the robot has 8 joints.
constexpr std::size_t kMaxDimension = 64;

// The distance of one query, a small value type. Four families:
// - euclidean:    d(x, y) = |x - y|.
// - axisWeighted: d(x, y) = sqrt(sum_i ((x_i - y_i) / v_i)^2), v_i > 0 (the paper's
//                 Definition 1); its unit ball is the ellipsoid with semi-axes v_i.
// - oriented:     a spheroid with semi-axis `along` on the unit vector u and `across` in every
//                 direction perpendicular to it:
//                 d^2 = (u.w)^2 / along^2 + (|w|^2 - (u.w)^2) / across^2, w = x - y.
// - planarArm:    the coordinates read as the joint angles of a planar arm with unit links:
//                 joint i sits at P_i(x) = sum_{j<=i} (cos t_j, sin t_j), t_j = x_1 + ... + x_j,
//                 and d(x, y) = sum_i w_i |P_i(x) - P_i(y)| with link weights w_i > 0 (all 1:
//                 the arm's own distance). Not a function of x - y, and 2*pi-periodic in each
//                 coordinate, so no Euclidean factor bounds it: the index scans every point.
// The first three satisfy lowerFactor() * |x - y| <= d(x, y) <= upperFactor() * |x - y|
// (planarArm reports 0 and infinity).
//
// squaredDistance() is the definition the index is exact against: the index computes each
// point's distance with the same operations in the same order, so its results and
// distances equal a brute-force scan with this function bit for bit.
class Metric {
 public:
  enum class Kind : std::uint8_t { kEuclidean, kAxisWeighted, kOriented, kPlanarArm };

  // All four throw std::invalid_argument for a dimension outside [1, kMaxDimension] or a
  // non-finite or non-positive scale. `direction` need not be unit length, only nonzero.
  static Metric euclidean(std::size_t dimension);
  static Metric axisWeighted(const double* v, std::size_t dimension);
  static Metric oriented(const double* direction, std::size_t dimension, double along,
                         double across);
  // `weights` may be null: every link weighs 1.
  static Metric planarArm(const double* weights, std::size_t dimension);

  Kind kind() const { return kind_; }
  std::size_t dimension() const { return dimension_; }
  double lowerFactor() const { return lower_factor_; }  // 1 / largest semi-axis
  double upperFactor() const { return upper_factor_; }  // 1 / smallest semi-axis

  double squaredDistance(const double* x, const double* y) const;
  double distance(const double* x, const double* y) const;

  // The numbers the index's kernels use. axisWeighted: 1 / v_i (1 for euclidean); planarArm:
  // the link weights w_i.
  const double* inverseScales() const { return inverse_scale_; }
  // oriented: the unit vector u, and 1 / along^2, 1 / across^2.
  const double* direction() const { return direction_; }
  double inverseAlongSquared() const { return inverse_along_sq_; }
  double inverseAcrossSquared() const { return inverse_across_sq_; }

 private:
  Metric(Kind kind, std::size_t dimension);

  Kind kind_;
  std::uint32_t dimension_;
  double lower_factor_ = 1, upper_factor_ = 1;
  double inverse_along_sq_ = 1, inverse_across_sq_ = 1;
  double inverse_scale_[kMaxDimension];
  double direction_[kMaxDimension];
};

// The planar arm's joint positions, walked out as every arm distance walks them: with
// t_i = x_0 + ... + x_i, joint i is at (jx[i], jy[i]) = sum_{j<=i} (cos t_j, sin t_j). A
// point's joints depend on the point alone, so the index and the planner compute them once a
// point and every distance from them (planarArmSum), bit for bit what squaredDistance gives.
void planarArmJoints(const double* x, std::size_t n, double* jx, double* jy);
// sum_i w_i |J_i(a) - J_i(b)| from two arms' joints (w: the link weights, null for all 1);
// the arm metric's squaredDistance(a, b) is its square.
double planarArmSum(const double* ax, const double* ay, const double* bx, const double* by,
                    const double* w, std::size_t n);

}  // namespace fdit::nn
