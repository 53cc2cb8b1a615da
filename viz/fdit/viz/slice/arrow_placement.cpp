// Where a query step's arrows go on the page: one per charge, from the query vertex, and the
// resultant.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "fdit/viz/slice/arrow_scale.h"
#include "fdit/viz/slice/figure_plan.h"
#include "fdit/viz/slice/slice_geometry.h"

namespace fdit::viz {
namespace {

double norm(const std::vector<double>& v) {
  return std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
}

Vec2 keepInside(Vec2 tail, Vec2 tip, const Rect& plot, double margin) {
  const Rect inner{plot.x + margin, plot.y + margin, plot.width - 2 * margin,
                   plot.height - 2 * margin};
  if (!inner.contains(tail)) return tip;
  const Vec2 d = tip - tail;
  double t = 1;
  auto limit = [&t](double from, double delta, double lo, double hi) {
    if (delta > 0 && from + t * delta > hi) t = (hi - from) / delta;
    if (delta < 0 && from + t * delta < lo) t = (lo - from) / delta;
  };
  limit(tail.x, d.x, inner.x, inner.right());
  limit(tail.y, d.y, inner.y, inner.bottom());
  return tail + d * t;
}

}  // namespace

void placeArrows(FigurePlan& plan) {
  if (plan.step == nullptr) return;
  const trace::RefinementStep& step = *plan.step;
  const Vec2 tail = plan.toPixel(plan.frame->query->centre);
  // Arrows scale with the query's first search area as drawn (its ball, at step 0), within
  // limits that keep them readable: every step of one query then draws a force of one size at
  // one length, so panels and stepper frames of its steps compare side by side (each step's
  // own ellipse would stretch them by up to a tenth between steps).
  double typical = 0.15 * plan.plot.width;
  const trace::RefinementStep& first = plan.frame->query->steps.front();
  std::optional<PlaneEllipse> area = plan.search_section;
  if (drawsAsEllipsoid(first.ellipsoid)) {
    if (auto ball = ellipsoidOf(plan.frame->query->centre, first.ellipsoid).section(plan.slice)) {
      area = ball;
    }
  }
  if (area)
    typical = plan.transform.pixelsPerUnit() * std::sqrt(area->semi_major * area->semi_minor);
  const double font = plan.sizes.font;
  const double longest = std::clamp(0.75 * typical, 2.0 * font, 0.2 * plan.plot.width);
  const double resultant_length = std::clamp(1.1 * typical, 2.6 * font, 0.28 * plan.plot.width);
  const double margin = plan.sizes.resultant_arrow.head_width;

  // An arrow is the scaled n-D arrow projected onto the plane (a force mostly across the plane
  // draws short), in page directions (y down).
  auto projected = [&plan](const std::vector<double>& v) {
    const Vec2 in_plane = plan.slice.project(v);
    return Vec2{in_plane.x, -in_plane.y} * (1 / norm(v));
  };
  std::vector<double> magnitudes;
  for (const trace::Charge& c : step.charges) {
    magnitudes.push_back(c.force.empty() ? 0 : norm(c.force));
  }
  const double decades = plan.options.arrow_decades ? *plan.options.arrow_decades
                                                    : ArrowScale::decadesSpanned(magnitudes);
  plan.arrow_decades = decades;
  const ArrowScale scale(plan.options.arrow_scaling, magnitudes, decades);
  plan.arrow_scale = scale.describe();
  std::vector<Vec2> arrows(step.charges.size());
  double reach = 0;
  for (std::size_t i = 0; i < step.charges.size(); ++i) {
    const double fraction = scale.fraction(magnitudes[i]);
    if (fraction > 0) arrows[i] = projected(step.charges[i].force) * fraction;
    reach = std::max(reach, arrows[i].length());
  }
  // In R^n every arrow is shortened by its projection; one common factor makes the longest
  // drawn arrow full length again and keeps their ratios (in R^2 it is 1).
  plan.charge_arrows.assign(step.charges.size(), std::nullopt);
  for (std::size_t i = 0; i < arrows.size() && reach > 0; ++i) {
    const Vec2 tip = tail + arrows[i] * (longest / reach);
    if ((tip - tail).length() < 0.5) continue;  // (almost) perpendicular to the plane
    plan.charge_arrows[i] =
        ArrowPlacement{tail, keepInside(tail, tip, plan.plot, margin), step.charges[i].sign > 0};
  }
  if (!step.resultant.empty() && norm(step.resultant) > 0) {
    const Vec2 tip = tail + projected(step.resultant) * resultant_length;
    if ((tip - tail).length() >= 0.5) {
      plan.resultant = ArrowPlacement{tail, keepInside(tail, tip, plan.plot, margin), true};
    }
  }
}

}  // namespace fdit::viz
