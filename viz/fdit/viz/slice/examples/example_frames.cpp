#include "fdit/viz/slice/examples/example_frames.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>

#include "fdit/common/rng.h"
#include "fdit/scene/generators.h"
#include "fdit/validity/box_world.h"

namespace fdit::viz::examples {
namespace {

using trace::SampleId;

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum);
}

void addSamples(SliceFrame& f, const validity::BoxWorld& world, std::size_t count,
                std::uint64_t seed) {
  StableRng rng(seed);
  const std::size_t n = f.dimension();
  for (std::size_t s = 0; s < count; ++s) {
    trace::Sample sample;
    sample.id = static_cast<SampleId>(f.samples.size());
    sample.x.resize(n);
    for (std::size_t i = 0; i < n; ++i) sample.x[i] = rng.uniform(f.lower[i], f.upper[i]);
    sample.valid = world.isValid(sample.x.data());
    f.samples.push_back(std::move(sample));
  }
}

// One refinement step (docs/design.md, readings 2-4): the k nearest samples to x under the metric
// of `direction` (v_i = max(|F_i| / max |F|, 0.1), scaled to unit product), their Coulomb forces
// with distances divided by the nearest, and Phi.
trace::RefinementStep refine(const SliceFrame& f, SampleId vertex, std::uint32_t k,
                             std::uint32_t number, const std::vector<double>& direction) {
  const std::size_t n = f.dimension();
  const std::vector<double>& x = f.samples[vertex].x;
  trace::RefinementStep step;
  step.step = number;
  step.direction = direction;
  std::vector<double> v(n);
  const double strongest =
      std::abs(*std::max_element(direction.begin(), direction.end(),
                                 [](double a, double b) { return std::abs(a) < std::abs(b); }));
  double log_product = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = std::max(std::abs(direction[i]) / strongest, 0.1);
    log_product += std::log(v[i]);
  }
  for (double& vi : v) vi /= std::exp(log_product / static_cast<double>(n));
  step.ellipsoid.model = "axis";
  step.ellipsoid.v = v;

  std::vector<std::pair<double, std::size_t>> by_metric;
  for (std::size_t s = 0; s < f.samples.size(); ++s) {
    if (s == vertex) continue;
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (f.samples[s].x[i] - x[i]) / v[i];
      sum += d * d;
    }
    by_metric.emplace_back(std::sqrt(sum), s);
  }
  std::partial_sort(by_metric.begin(), by_metric.begin() + k, by_metric.end());
  step.ellipsoid.radius = by_metric[k - 1].first;

  double nearest = std::numeric_limits<double>::infinity();
  for (std::uint32_t c = 0; c < k; ++c) {
    nearest = std::min(nearest, distance(f.samples[by_metric[c].second].x, x));
  }
  step.resultant.assign(n, 0.0);
  for (std::uint32_t c = 0; c < k; ++c) {
    const trace::Sample& s = f.samples[by_metric[c].second];
    trace::Charge charge;
    charge.id = s.id;
    charge.sign = s.valid ? 1 : -1;
    charge.distance = distance(s.x, x);
    charge.metric_distance = by_metric[c].first;
    charge.force.assign(n, 0.0);
    if (charge.distance > 0) {
      const double magnitude = charge.sign * std::pow(nearest / charge.distance, double(n - 1));
      for (std::size_t i = 0; i < n; ++i) {
        charge.force[i] = magnitude * (s.x[i] - x[i]) / charge.distance;
        step.resultant[i] += charge.force[i];
      }
    }
    (s.valid ? step.positives : step.negatives) += 1;
    step.charges.push_back(std::move(charge));
  }
  step.phi = static_cast<double>(step.negatives) / k;
  return step;
}

// Alg. 1: a ball first, then ellipsoids along the last resultant while Phi >= 0.1, at most 8.
trace::QueryEvent refinedQuery(const SliceFrame& f, SampleId vertex, std::uint32_t k) {
  trace::QueryEvent q;
  q.batch = f.batch;
  q.vertex = vertex;
  q.centre = f.samples[vertex].x;
  q.k = k;
  q.elliptical = true;
  q.steps.push_back(refine(f, vertex, k, 0, std::vector<double>(f.dimension(), 1.0)));
  while (q.steps.back().phi >= 0.1 && q.steps.size() < 8) {
    q.steps.push_back(
        refine(f, vertex, k, static_cast<std::uint32_t>(q.steps.size()), q.steps.back().resultant));
  }
  q.chosen_step = static_cast<std::uint32_t>(q.steps.size() - 1);
  for (const trace::Charge& c : q.steps.back().charges) {
    if (c.sign > 0) q.neighbours.push_back(c.id);
  }
  return q;
}

bool edgeFree(const validity::BoxWorld& world, const std::vector<double>& a,
              const std::vector<double>& b, double resolution) {
  const int checks = static_cast<int>(std::ceil(distance(a, b) / resolution));
  std::vector<double> q(a.size());
  for (int c = 1; c < checks; ++c) {
    const double t = static_cast<double>(c) / checks;
    for (std::size_t i = 0; i < a.size(); ++i) q[i] = a[i] + t * (b[i] - a[i]);
    if (!world.isValid(q.data())) return false;
  }
  return true;
}

// The shortest-path tree from the start over the r-disc graph of the valid samples, and the
// path to the goal in it when the goal is reached.
void addTree(SliceFrame& f, const validity::BoxWorld& world, double radius, double resolution) {
  const std::size_t count = f.samples.size();
  std::vector<double> cost(count, std::numeric_limits<double>::infinity());
  std::vector<SampleId> parent(count, trace::kNoSample);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[0] = 0;
  open.push({0, 0});
  std::vector<char> done(count, 0);
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u != 0) f.tree.push_back({parent[u], static_cast<SampleId>(u)});
    for (std::size_t w = 0; w < count; ++w) {
      if (done[w] || !f.samples[w].valid) continue;
      const double d = distance(f.samples[u].x, f.samples[w].x);
      if (d > radius || c + d >= cost[w]) continue;
      if (!edgeFree(world, f.samples[u].x, f.samples[w].x, resolution)) continue;
      cost[w] = c + d;
      parent[w] = static_cast<SampleId>(u);
      open.push({cost[w], w});
    }
  }
  if (!done[1]) return;
  for (SampleId at = 1; at != trace::kNoSample; at = parent[at]) f.path.push_back(at);
  std::reverse(f.path.begin(), f.path.end());
  f.best_cost = cost[1];
}

SliceFrame problemFrame(std::size_t n, std::vector<validity::Box> obstacles,
                        std::vector<double> start, std::vector<double> goal,
                        std::vector<double> vertex) {
  SliceFrame f;
  f.lower.assign(n, 0.0);
  f.upper.assign(n, 1.0);
  f.obstacles = std::move(obstacles);
  f.start = start;
  f.goal = goal;
  f.batch = 2;
  // Batch 0 holds the start and the goal (ids 0, 1); the vertex is placed by hand (id 2).
  f.samples.push_back({0, std::move(start), true});
  f.samples.push_back({1, std::move(goal), true});
  f.samples.push_back({2, std::move(vertex), true});
  return f;
}

SliceFrame finish(SliceFrame f, const ExampleParams& p, std::uint64_t default_seed,
                  double tree_radius, double resolution) {
  const validity::BoxWorld world(f.lower, f.upper, f.obstacles);
  addSamples(f, world, p.samples, p.seed != 0 ? p.seed : default_seed);
  if (p.tree) addTree(f, world, tree_radius, resolution);
  if (p.query) {
    f.query = refinedQuery(f, 2, p.k);
    f.step = f.query->steps.size() - 1;
  }
  return f;
}

}  // namespace

SliceFrame corridorFrame(const ExampleParams& p) {
  SliceFrame f =
      problemFrame(2, scene::corridorWalls({0.35, 0.65, 0.5, 0.1}), {0.1, 0.15}, {0.9, 0.85},
                   p.vertex.empty() ? std::vector<double>{0.36, 0.5} : p.vertex);
  return finish(std::move(f), p, 3, 0.1, 0.002);
}

SliceFrame dividingWallsFrame(std::size_t n, const ExampleParams& p) {
  std::vector<double> start(n, 0.5), goal(n, 0.5), vertex(n, 0.5);
  start[0] = 0.1;
  goal[0] = 0.9;
  vertex[0] = 0.2;
  vertex[1] = 4.0 / 7.0;
  if (!p.vertex.empty()) vertex = p.vertex;
  SliceFrame f = problemFrame(n, scene::dividingWalls(n), start, goal, vertex);
  return finish(std::move(f), p, 7, 0.35, 0.01);
}

}  // namespace fdit::viz::examples
