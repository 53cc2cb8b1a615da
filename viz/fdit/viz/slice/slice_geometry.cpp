#include "fdit/viz/slice/slice_geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace fdit::viz {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

void requirePositive(double value, const std::string& what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(what + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

void requireLength(const std::vector<double>& v, std::size_t n, const std::string& what) {
  if (v.size() != n) {
    throw std::invalid_argument(what + " has " + std::to_string(v.size()) +
                                " components, expected " + std::to_string(n));
  }
}

}  // namespace

double Slice::offPlane(trace::PointView q) const {
  double off = 0;
  for (std::size_t k = 0; k < through.size(); ++k) {
    if (k == axis_x || k == axis_y) continue;
    off = std::max(off, std::abs(q[k] - through[k]));
  }
  return off;
}

void checkSlice(const Slice& slice) {
  const std::size_t n = slice.dimension();
  if (n < 2) throw std::invalid_argument("a slice needs a point in at least 2 dimensions");
  if (slice.axis_x >= n || slice.axis_y >= n) {
    throw std::invalid_argument("slice axes (" + std::to_string(slice.axis_x) + ", " +
                                std::to_string(slice.axis_y) + ") must be below the dimension " +
                                std::to_string(n));
  }
  if (slice.axis_x == slice.axis_y) {
    throw std::invalid_argument("slice axes must differ, got " + std::to_string(slice.axis_x) +
                                " twice");
  }
  if (!(slice.slab_half_width >= 0)) {
    throw std::invalid_argument("slab half-width must be >= 0, got " +
                                std::to_string(slice.slab_half_width));
  }
}

double inPlaneShare(const std::vector<double>& v, const Slice& slice) {
  const double whole = std::sqrt(dot(v, v));
  if (whole == 0) return 0;
  return slice.project(v).length() / whole;
}

std::optional<PlaneBox> boxSection(const std::vector<double>& lower,
                                   const std::vector<double>& upper, const Slice& slice) {
  for (std::size_t k = 0; k < slice.dimension(); ++k) {
    if (k == slice.axis_x || k == slice.axis_y) continue;
    if (slice.through[k] < lower[k] || slice.through[k] > upper[k]) return std::nullopt;
  }
  return PlaneBox{slice.project(lower), slice.project(upper)};
}

Ellipsoid::Ellipsoid(std::vector<double> centre, std::vector<double> diagonal, double beta,
                     std::vector<double> u)
    : centre_(std::move(centre)), diagonal_(std::move(diagonal)), beta_(beta), u_(std::move(u)) {}

Ellipsoid Ellipsoid::axisAligned(std::vector<double> centre, const std::vector<double>& semi_axes) {
  requireLength(semi_axes, centre.size(), "the semi-axes");
  std::vector<double> diagonal(semi_axes.size());
  for (std::size_t i = 0; i < semi_axes.size(); ++i) {
    requirePositive(semi_axes[i], "semi-axis " + std::to_string(i));
    diagonal[i] = 1 / (semi_axes[i] * semi_axes[i]);
  }
  return Ellipsoid(std::move(centre), std::move(diagonal), 0, {});
}

Ellipsoid Ellipsoid::spheroid(std::vector<double> centre, std::vector<double> axis, double along,
                              double across) {
  requireLength(axis, centre.size(), "the spheroid's axis");
  requirePositive(along, "the semi-axis along the spheroid's axis");
  requirePositive(across, "the semi-axis across the spheroid's axis");
  const double norm = std::sqrt(dot(axis, axis));
  requirePositive(norm, "the length of the spheroid's axis");
  for (double& a : axis) a /= norm;
  // A = I / across^2 + (1 / along^2 - 1 / across^2) u u^T.
  const double d = 1 / (across * across);
  std::vector<double> diagonal(centre.size(), d);
  return Ellipsoid(std::move(centre), std::move(diagonal), 1 / (along * along) - d,
                   std::move(axis));
}

double Ellipsoid::form(std::size_t i, std::size_t j) const {
  const double rank_one = beta_ == 0 ? 0 : beta_ * u_[i] * u_[j];
  return (i == j ? diagonal_[i] : 0) + rank_one;
}

double Ellipsoid::level(const std::vector<double>& x) const {
  double sum = 0, along = 0;
  for (std::size_t k = 0; k < centre_.size(); ++k) {
    const double d = x[k] - centre_[k];
    sum += diagonal_[k] * d * d;
    if (beta_ != 0) along += u_[k] * d;
  }
  return sum + beta_ * along * along;
}

double Ellipsoid::halfExtent(std::size_t axis) const {
  // Sherman-Morrison: (D + beta u u^T)^-1 = D^-1 - beta D^-1 u u^T D^-1 / (1 + beta u^T D^-1 u).
  double inverse = 1 / diagonal_[axis];
  if (beta_ != 0) {
    double spread = 0;
    for (std::size_t k = 0; k < u_.size(); ++k) spread += u_[k] * u_[k] / diagonal_[k];
    const double w = u_[axis] / diagonal_[axis];
    inverse -= beta_ * w * w / (1 + beta_ * spread);
  }
  return std::sqrt(std::max(inverse, 0.0));
}

std::optional<PlaneEllipse> Ellipsoid::section(const Slice& slice) const {
  // Points of the plane: through + s e_x + t e_y. With d = through - c and y = (s, t) the
  // condition is y^T B y + 2 g^T y + h <= 1, B the (x, y) block of A, g those rows of A d,
  // h = d^T A d. Completing the square: (y - y0)^T B (y - y0) <= 1 - h - g^T y0 with y0 = -B^-1 g.
  const std::size_t ax = slice.axis_x, ay = slice.axis_y;
  std::vector<double> d(centre_.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = slice.through[k] - centre_[k];
  const double u_d = beta_ == 0 ? 0 : dot(u_, d);
  auto a_times_d = [&](std::size_t i) {
    return diagonal_[i] * d[i] + (beta_ == 0 ? 0 : beta_ * u_[i] * u_d);
  };
  double h = beta_ * u_d * u_d;
  for (std::size_t k = 0; k < d.size(); ++k) h += diagonal_[k] * d[k] * d[k];
  const double bxx = form(ax, ax), bxy = form(ax, ay), byy = form(ay, ay);
  const double gx = a_times_d(ax), gy = a_times_d(ay);
  const double det = bxx * byy - bxy * bxy;
  if (!(det > 0)) return std::nullopt;
  const Vec2 y0{-(byy * gx - bxy * gy) / det, -(bxx * gy - bxy * gx) / det};
  const double room = 1 - h - (gx * y0.x + gy * y0.y);
  if (!(room > 0)) return std::nullopt;

  // The ellipse y^T (B / room) y = 1: semi-axes 1 / sqrt(eigenvalues), the major one on the
  // smaller eigenvalue, whose eigenvector is a quarter turn from the larger one's.
  const double p = bxx / room, q = bxy / room, r = byy / room;
  const double mean = (p + r) / 2, spread = std::hypot((p - r) / 2, q);
  const double small = mean - spread, large = mean + spread;
  double angle = 0.5 * std::atan2(2 * q, p - r) + M_PI / 2;
  if (angle > M_PI / 2) angle -= M_PI;
  PlaneEllipse e;
  e.centre = slice.project(slice.through) + y0;
  e.semi_major = 1 / std::sqrt(small);
  e.semi_minor = 1 / std::sqrt(large);
  e.angle = angle;
  return e;
}

bool drawsAsEllipsoid(const trace::Ellipsoid& record) {
  return record.model != "arm";
}

Ellipsoid ellipsoidOf(const std::vector<double>& centre, const trace::Ellipsoid& record) {
  requirePositive(record.radius, "the ellipsoid's radius");
  if (record.model == "axis") {
    requireLength(record.v, centre.size(), "the ellipsoid's v");
    std::vector<double> semi_axes(record.v.size());
    for (std::size_t i = 0; i < semi_axes.size(); ++i) semi_axes[i] = record.radius * record.v[i];
    return Ellipsoid::axisAligned(centre, semi_axes);
  }
  if (record.model == "oriented") {
    return Ellipsoid::spheroid(centre, record.axis_direction, record.radius * record.along_scale,
                               record.radius * record.across_scale);
  }
  throw std::invalid_argument("unknown ellipsoid model '" + record.model +
                              "', expected 'axis' or 'oriented'");
}

std::optional<Ellipsoid> informedSet(const std::vector<double>& start,
                                     const std::vector<double>& goal, double best_cost) {
  requireLength(goal, start.size(), "the goal");
  if (!std::isfinite(best_cost)) return std::nullopt;
  std::vector<double> axis(start.size()), centre(start.size());
  for (std::size_t k = 0; k < start.size(); ++k) {
    axis[k] = goal[k] - start[k];
    centre[k] = (start[k] + goal[k]) / 2;
  }
  const double c_min = std::sqrt(dot(axis, axis));
  if (!(best_cost > c_min) || c_min == 0) return std::nullopt;
  const double along = best_cost / 2;
  const double across = std::sqrt(best_cost * best_cost - c_min * c_min) / 2;
  return Ellipsoid::spheroid(std::move(centre), std::move(axis), along, across);
}

std::pair<std::size_t, std::size_t> defaultAxes(std::size_t dimension, const Ellipsoid* ellipsoid,
                                                const std::vector<double>* force) {
  if (dimension <= 2 || (ellipsoid == nullptr && force == nullptr)) return {0, 1};
  std::vector<double> extent(dimension, 0), push(dimension, 0);
  for (std::size_t i = 0; i < dimension; ++i) {
    if (ellipsoid != nullptr) extent[i] = ellipsoid->halfExtent(i);
    if (force != nullptr && force->size() == dimension) push[i] = std::abs((*force)[i]);
  }
  const double widest = *std::max_element(extent.begin(), extent.end());
  auto same = [widest](double a, double b) { return std::abs(a - b) <= 1e-9 * widest; };
  // A linear scan, not a sort: "same" with a tolerance is not a strict weak order.
  auto better = [&](std::size_t a, std::size_t b) {
    if (!same(extent[a], extent[b])) return extent[a] > extent[b];
    return push[a] > push[b];
  };
  std::size_t order[2] = {0, 1};
  if (better(1, 0)) std::swap(order[0], order[1]);
  for (std::size_t i = 2; i < dimension; ++i) {
    if (better(i, order[0])) {
      order[1] = order[0];
      order[0] = i;
    } else if (better(i, order[1])) {
      order[1] = i;
    }
  }
  return {std::min(order[0], order[1]), std::max(order[0], order[1])};
}

}  // namespace fdit::viz
