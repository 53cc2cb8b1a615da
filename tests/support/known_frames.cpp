#include "support/known_frames.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "fdit/scene/generators.h"

namespace fdit::viz::test {
namespace {

void add(SliceFrame& f, trace::SampleId id, std::vector<double> x, bool valid) {
  f.addSample(id, x, valid);
}

trace::PointView at(const SliceFrame& f, trace::SampleId id) {
  for (const auto& s : f.samples) {
    if (s.id == id) return s.x;
  }
  throw std::logic_error("no sample " + std::to_string(id));
}

}  // namespace

void fillForces(const SliceFrame& f, trace::RefinementStep& step) {
  const std::vector<double>& x = f.query->centre;
  const std::size_t n = x.size();
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& c : step.charges) {
    double d = 0;
    for (std::size_t i = 0; i < n; ++i) d += std::pow(at(f, c.id)[i] - x[i], 2);
    nearest = std::min(nearest, std::sqrt(d));
  }
  step.resultant.assign(n, 0);
  step.positives = step.negatives = 0;
  for (auto& c : step.charges) {
    const auto& y = at(f, c.id);
    double d = 0;
    for (std::size_t i = 0; i < n; ++i) d += std::pow(y[i] - x[i], 2);
    c.distance = std::sqrt(d);
    const double magnitude = c.sign * std::pow(nearest / c.distance, double(n - 1));
    c.force.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      c.force[i] = magnitude * (y[i] - x[i]) / c.distance;
      step.resultant[i] += c.force[i];
    }
    (c.sign > 0 ? step.positives : step.negatives) += 1;
  }
  step.phi = static_cast<double>(step.negatives) / static_cast<double>(step.charges.size());
}

SliceFrame knownCorridor() {
  SliceFrame f;
  f.lower = {0, 0};
  f.upper = {1, 1};
  f.obstacles = scene::corridorWalls({0.35, 0.65, 0.5, 0.1});
  f.start = {0.1, 0.15};
  f.goal = {0.9, 0.85};
  f.batch = 1;
  add(f, 0, f.start, true);
  add(f, 1, f.goal, true);
  add(f, 2, {0.3, 0.5}, true);
  add(f, 20, {0.15, 0.8}, true);
  add(f, 21, {0.5, 0.9}, false);
  add(f, 22, {0.8, 0.3}, true);
  add(f, 23, {0.5, 0.5}, true);
  const std::vector<std::vector<double>> valid{
      {0.25, 0.5}, {0.3, 0.58}, {0.3, 0.42}, {0.22, 0.55}, {0.33, 0.5}};
  const std::vector<std::vector<double>> invalid{{0.36, 0.43}, {0.37, 0.58}};
  trace::QueryEvent q;
  q.batch = 1;
  q.query = 5;
  q.vertex = 2;
  q.centre = {0.3, 0.5};
  q.k = kValidCharges + kInvalidCharges;
  q.elliptical = true;
  trace::RefinementStep step;
  step.step = 1;
  step.direction = {1.5, 1 / 1.5};
  step.ellipsoid.model = "axis";
  step.ellipsoid.v = {1.5, 1 / 1.5};
  step.ellipsoid.radius = 0.13;
  trace::SampleId id = 10;
  for (const auto& x : valid) {
    add(f, id, x, true);
    step.charges.push_back({id++, 1, 0, 0, {}});
  }
  for (const auto& x : invalid) {
    add(f, id, x, false);
    step.charges.push_back({id++, -1, 0, 0, {}});
  }
  q.steps.push_back(step);
  f.query = q;
  fillForces(f, f.query->steps[0]);
  f.tree = {{0, 20}, {0, 2}, {2, 23}, {23, 1}};
  f.path = {0, 2, 23, 1};
  return f;
}

SliceFrame knownOrientedQuery(double angle) {
  SliceFrame f = knownCorridor();
  trace::Ellipsoid& e = f.query->steps[0].ellipsoid;
  e.model = "oriented";
  e.v.clear();
  e.axis_direction = {std::cos(angle), std::sin(angle)};
  e.radius = 0.05;
  e.along_scale = 3;
  e.across_scale = 1;
  return f;
}

SliceFrame knownSlab() {
  SliceFrame f;
  f.lower = {0, 0, 0};
  f.upper = {1, 1, 1};
  f.start = {0.1, 0.1, 0.5};
  f.goal = {0.9, 0.9, 0.5};
  add(f, 3, {0.3, 0.3, 0.52}, true);
  add(f, 4, {0.7, 0.7, 0.9}, true);
  add(f, 5, {0.7, 0.3, 0.1}, false);
  return f;
}

FigureOptions knownSlabOptions() {
  FigureOptions options;
  options.through = std::vector<double>{0.5, 0.5, 0.5};
  options.slab_half_width = 0.05;
  return options;
}

}  // namespace fdit::viz::test
