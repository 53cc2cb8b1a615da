#pragma once

// The maths of a 2D slice through R^n: which plane, what of a box or an ellipsoid lies in it,
// and where points and vectors land. Nothing here draws; plane coordinates are world units
// with y up.

#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "fdit/trace/point_view.h"
#include "fdit/trace/records/events.h"
#include "fdit/viz/slice/vec2.h"

namespace fdit::viz {

// The plane through `through` spanned by coordinate axes `axis_x` and `axis_y`, and a slab
// around it: a point counts as on the slice when it is within `slab_half_width` of `through`
// along every other axis.
struct Slice {
  std::size_t axis_x = 0, axis_y = 1;
  std::vector<double> through;
  double slab_half_width = std::numeric_limits<double>::infinity();

  std::size_t dimension() const { return through.size(); }
  // The point's (or vector's) two in-plane coordinates.
  Vec2 project(trace::PointView q) const { return {q[axis_x], q[axis_y]}; }
  Vec2 project(const std::vector<double>& q) const { return project(trace::PointView(q)); }
  // Largest distance from `through` along the axes the plane does not span (0 in R^2).
  double offPlane(trace::PointView q) const;
  double offPlane(const std::vector<double>& q) const { return offPlane(trace::PointView(q)); }
  bool onSlab(trace::PointView q) const { return offPlane(q) <= slab_half_width; }
  bool onSlab(const std::vector<double>& q) const { return onSlab(trace::PointView(q)); }
};

// Throws std::invalid_argument naming the problem: equal or out-of-range axes, an empty
// `through`, a negative or NaN slab.
void checkSlice(const Slice& slice);

// |(v_x, v_y)| / |v|: how much of a vector the slice shows (1 in R^2, 0 for the zero vector).
double inPlaneShare(const std::vector<double>& v, const Slice& slice);

// A closed axis-aligned rectangle in the plane.
struct PlaneBox {
  Vec2 lower, upper;
};

// The box's cross-section with the slice plane; nothing when `through` lies outside the box
// along an axis the plane does not span (a closed box: on a face counts as inside).
std::optional<PlaneBox> boxSection(const std::vector<double>& lower,
                                   const std::vector<double>& upper, const Slice& slice);

// An ellipse in the plane. `angle`: radians from the plane's x axis to the major axis,
// counter-clockwise (y up), in (-pi/2, pi/2].
struct PlaneEllipse {
  Vec2 centre;
  double semi_major = 0, semi_minor = 0;
  double angle = 0;
};

// A solid ellipsoid {x : (x - c)^T A (x - c) <= 1} whose form is a diagonal plus a rank-one
// term, A = diag(d) + beta u u^T. That covers both of the trace's models (axis-aligned: beta =
// 0; a spheroid about a unit axis u) and the informed set, and keeps every operation O(n).
class Ellipsoid {
 public:
  // Semi-axis semi_axes[i] along coordinate axis i (the paper's Definition 1 with radius folded
  // in).
  static Ellipsoid axisAligned(std::vector<double> centre, const std::vector<double>& semi_axes);
  // Semi-axis `along` on the direction `axis` (normalised here) and `across` in every
  // direction perpendicular to it.
  static Ellipsoid spheroid(std::vector<double> centre, std::vector<double> axis, double along,
                            double across);

  std::size_t dimension() const { return centre_.size(); }
  const std::vector<double>& centre() const { return centre_; }
  // (x - c)^T A (x - c): below 1 inside, 1 on the surface.
  double level(const std::vector<double>& x) const;
  // Half the width of the bounding box along `axis`: sqrt((A^-1)_ii).
  double halfExtent(std::size_t axis) const;

  // The cross-section with the slice plane, or nothing when they do not meet (or only touch).
  std::optional<PlaneEllipse> section(const Slice& slice) const;

 private:
  Ellipsoid(std::vector<double> centre, std::vector<double> diagonal, double beta,
            std::vector<double> u);
  // Entry (i, j) of A.
  double form(std::size_t i, std::size_t j) const;

  std::vector<double> centre_;
  std::vector<double> diagonal_;
  double beta_ = 0;
  std::vector<double> u_;  // unit vector; empty when beta_ == 0
};

// A query step's ellipsoid from its trace record: `axis` has semi-axes radius * v[i];
// `oriented` is a spheroid with semi-axes radius * along_scale on axis_direction and radius *
// across_scale across it. Throws std::invalid_argument for an unknown model, a wrong length or
// a non-positive size.
Ellipsoid ellipsoidOf(const std::vector<double>& centre, const trace::Ellipsoid& record);
// False for a step whose search shape is no ellipsoid in the coordinates (model `arm`, the
// planar arm's distance): figures then draw its charges without a shape.
bool drawsAsEllipsoid(const trace::Ellipsoid& record);

// The informed set {x : |x - start| + |x - goal| <= best_cost}, a prolate spheroid with foci
// start and goal; nothing while no solution is known (best_cost infinite) or when it is a
// segment (best_cost == |goal - start|).
std::optional<Ellipsoid> informedSet(const std::vector<double>& start,
                                     const std::vector<double>& goal, double best_cost);

// The default slice axes, in increasing order: the two along which `ellipsoid` reaches
// furthest (halfExtent), ties broken by the larger |force_i|, then the lower index. (0, 1) in
// R^2 or when neither is given.
std::pair<std::size_t, std::size_t> defaultAxes(std::size_t dimension, const Ellipsoid* ellipsoid,
                                                const std::vector<double>* force);

}  // namespace fdit::viz
