#include "fdit/planners/informed/neighbour_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdit/force/charge_set.h"
#include "fdit/force/coulomb.h"
#include "fdit/force/search_shape.h"

namespace fdit::planners {

NeighbourFinder::NeighbourFinder(SearchGraph& graph, const NeighbourParams& params,
                                 std::vector<double> goal)
    : graph_(graph),
      params_(params),
      goal_(std::move(goal)),
      n_(graph.dimension()),
      falloff_(params.falloff < 0 ? static_cast<double>(graph.dimension()) - 1 : params.falloff),
      ones_(graph.dimension(), 1.0),
      v_(graph.dimension()),
      direction_(graph.dimension()),
      shape_direction_(graph.dimension()) {}

void NeighbourFinder::setNeighbourhood(std::size_t k, double radius) {
  k_ = k;
  radius_ = radius;
}

void NeighbourFinder::gather(const double* x, VertexId exclude, const nn::Metric& metric,
                             bool with_invalid, std::size_t k, std::vector<nn::Neighbour>& out) {
  const bool by_radius = k == 0;
  if (by_radius) {
    graph_.validIndex().withinRadius(x, radius_, metric, out, exclude);
  } else {
    graph_.validIndex().nearest(x, k, metric, out, exclude);
  }
  if (!with_invalid || graph_.invalidIndex().size() == 0) return;
  // The k nearest of the union are the k nearest of the two k-nearest lists, merged.
  from_valid_.swap(out);
  if (by_radius) {
    graph_.invalidIndex().withinRadius(x, radius_, metric, from_invalid_, exclude);
  } else {
    graph_.invalidIndex().nearest(x, k, metric, from_invalid_, exclude);
  }
  nn::mergeNearest(from_valid_, from_invalid_,
                   by_radius ? from_valid_.size() + from_invalid_.size() : k, out);
}

void NeighbourFinder::reclaim(trace::QueryEvent& record) {
  for (std::size_t i = 0; i < record.steps.size(); ++i)
    record_pool_[i] = std::move(record.steps[i]);
  record.steps.clear();
}

bool NeighbourFinder::sameMembers(const Step& a, const Step& b) {
  if (a.members.size() != b.members.size()) return false;
  for (std::size_t i = 0; i < a.members.size(); ++i) {
    if (a.members[i].id != b.members[i].id) return false;
  }
  return true;
}

void NeighbourFinder::score(Step& step) const {
  step.has_force = false;  // new members: any earlier resultant is stale
  step.negatives = step.positives = 0;
  for (const auto& m : step.members) {
    graph_.isValidSample(m.id) ? ++step.positives : ++step.negatives;
  }
  const double total = static_cast<double>(step.members.size());
  if (params_.phi_definition == PhiDefinition::kRatio) {
    step.phi = step.positives ? step.negatives / static_cast<double>(step.positives)
                              : (step.negatives ? std::numeric_limits<double>::infinity() : 0.0);
  } else {
    step.phi = total > 0 ? step.negatives / total : 0.0;
  }
}

void NeighbourFinder::resultant(const double* x, Step& step) {
  if (step.has_force) return;
  const std::size_t m = step.members.size();
  positions_.resize(m * n_);
  signs_.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double* p = graph_.coordinates(step.members[i].id);
    std::copy(p, p + n_, positions_.begin() + static_cast<std::ptrdiff_t>(i * n_));
    signs_[i] = graph_.isValidSample(step.members[i].id) ? 1 : -1;
  }
  force::ForceOptions options;
  options.falloff = falloff_;
  options.goal = params_.goal_pull ? goal_.data() : nullptr;
  options.normalise =
      params_.normalise ? force::Normalisation::kAfterPull : force::Normalisation::kOff;
  step.force.resize(n_);
  contributions_.resize(m * n_);
  const force::ChargeSet charges{n_, m, positions_.data(), signs_.data()};
  step.coherence =
      force::coulombForce(x, charges, options, step.force.data(), contributions_.data()).coherence;
  step.has_force = true;
}

nn::Metric NeighbourFinder::shape(const std::vector<double>& direction, double coherence,
                                  trace::Ellipsoid* out) {
  if (params_.ellipse == EllipseModel::kOriented) {
    auto s = force::orientedSpheroid(direction.data(), n_, coherence, params_.v_min,
                                     shape_direction_.data());
    if (params_.stretch == Stretch::kAcross) {  // oblate: the same volume, short along the force
      s.along = 1 / s.along;
      s.across = 1 / s.across;
    }
    if (out) {
      out->model = "oriented";
      out->v.clear();
      out->axis_direction.assign(shape_direction_.begin(), shape_direction_.end());
      out->along_scale = s.along;
      out->across_scale = s.across;
    }
    return nn::Metric::oriented(shape_direction_.data(), n_, s.along, s.across);
  }
  force::axisScales(direction.data(), n_, params_.v_min, v_.data());
  if (params_.stretch == Stretch::kAcross) {  // prod v = 1 still holds for the reciprocals
    for (double& vi : v_) vi = 1 / vi;
  }
  if (out) {
    out->model = "axis";
    out->v.assign(v_.begin(), v_.end());
    out->axis_direction.clear();
    out->along_scale = out->across_scale = 1;
  }
  return nn::Metric::axisWeighted(v_.data(), n_);
}

void NeighbourFinder::record(const double* x, Step& step, const std::vector<double>& direction,
                             const trace::Ellipsoid& ellipsoid, bool with_charges,
                             trace::RefinementStep& out) {
  out.direction.assign(direction.begin(), direction.end());
  out.ellipsoid = ellipsoid;
  out.ellipsoid.radius = step.members.empty() ? 0.0 : step.members.back().distance();
  out.negatives = step.negatives;
  out.positives = step.positives;
  out.phi = step.phi;
  resultant(x, step);
  out.resultant.assign(step.force.begin(), step.force.end());
  if (!with_charges) {
    out.charges.clear();
    return;
  }
  // Resized, not cleared: the charges kept keep their force vectors' memory (clearing freed
  // one vector per charge per step, and allocating it again was most of a record's cost).
  out.charges.resize(step.members.size());
  for (std::size_t i = 0; i < step.members.size(); ++i) {
    trace::Charge& c = out.charges[i];
    c.id = step.members[i].id;
    c.sign = signs_[i];
    c.distance = graph_.distanceTo(c.id, x);
    c.metric_distance = step.members[i].distance();
    c.force.assign(contributions_.begin() + static_cast<std::ptrdiff_t>(i * n_),
                   contributions_.begin() + static_cast<std::ptrdiff_t>((i + 1) * n_));
  }
}

void NeighbourFinder::keepValid(VertexId v, const std::vector<nn::Neighbour>& members,
                                std::vector<VertexId>& out) {
  const bool v_goal = graph_.vertex(v).goal;
  for (const auto& m : members) {
    if (!graph_.isValidSample(m.id)) continue;
    if (v_goal && graph_.vertex(m.id).goal) continue;
    if (graph_.edges().isBlacklisted(v, m.id)) continue;
    out.push_back(m.id);
  }
}

void NeighbourFinder::recordStep(const double* x, Step& step, bool with_charges) {
  if (record_pool_.size() <= recorded_) record_pool_.emplace_back();
  trace::RefinementStep& slot = record_pool_[recorded_];
  slot.step = static_cast<std::uint32_t>(recorded_++);
  record(x, step, direction_, ellipsoid_, with_charges, slot);
}

NeighbourFinder::Step& NeighbourFinder::ball(const double* x, VertexId v, bool with_invalid) {
  // The paper's initial force direction of all ones: the ball, as the Euclidean metric itself,
  // so that a search that never refines finds exactly what EIT*'s plain k-NN finds.
  direction_.assign(ones_.begin(), ones_.end());
  Step& step = steps_[0];
  step.metric = nn::Metric::euclidean(n_);
  ellipsoid_.model = "axis";
  ellipsoid_.v.assign(ones_.begin(), ones_.end());
  ellipsoid_.axis_direction.clear();
  gather(x, v, step.metric, with_invalid, k_, step.members);
  score(step);
  return step;
}

std::size_t NeighbourFinder::refine(const double* x, VertexId v, bool with_invalid, bool recording,
                                    bool with_charges) {
  std::size_t chosen = 0;
  std::size_t taken = 1;
  Step* current = &steps_[0];
  while (current->phi >= params_.phi_max && taken <= params_.max_steps) {
    // The previous set's resultant shapes the next ellipsoid.
    resultant(x, *current);
    direction_.assign(current->force.begin(), current->force.end());
    Step& next = steps_[taken];
    next.metric = shape(direction_, current->coherence, recording ? &ellipsoid_ : nullptr);
    gather(x, v, next.metric, with_invalid, k_, next.members);
    score(next);
    ++refinement_steps_;
    if (recording) recordStep(x, next, with_charges);
    const bool rose = next.phi > current->phi;
    // The same members in the same order give the same force to the last bit, so every
    // further step would repeat this one: a fixed point ends the loop.
    const bool repeated = sameMembers(next, *current);
    current = &next;
    ++taken;
    if (params_.stop_rule == StopRule::kRise && rose) break;  // keep the set before the rise
    chosen = taken - 1;
    if (repeated) break;
  }
  if (params_.keep == KeepRule::kBest) {
    chosen = 0;
    for (std::size_t s = 1; s < taken; ++s) {
      if (steps_[s].phi < steps_[chosen].phi) chosen = s;
    }
  }
  return chosen;
}

void NeighbourFinder::widenedNeighbours(const double* x, VertexId v, std::size_t chosen,
                                        bool with_invalid, bool recording,
                                        std::vector<VertexId>& out) {
  // The authors' final query: far more samples under the kept metric, then only those that are
  // also among the plain k nearest valid samples.
  const double wide =
      std::ceil(std::pow(static_cast<double>(k_), std::log2(static_cast<double>(n_))));
  const std::size_t k_wide =
      static_cast<std::size_t>(std::min(wide, static_cast<double>(graph_.sampleCount())));
  Step& widened = steps_[params_.max_steps + 1];
  widened.metric = steps_[chosen].metric;
  gather(x, v, widened.metric, with_invalid, k_wide, widened.members);
  score(widened);
  gather(x, v, nn::Metric::euclidean(n_), false, k_, plain_neighbours_);
  plain_ids_.clear();
  for (const auto& m : plain_neighbours_) plain_ids_.push_back(m.id);
  std::sort(plain_ids_.begin(), plain_ids_.end());
  auto& members = widened.members;
  members.erase(std::remove_if(members.begin(), members.end(),
                               [&](const nn::Neighbour& m) {
                                 return !std::binary_search(plain_ids_.begin(), plain_ids_.end(),
                                                            m.id);
                               }),
                members.end());
  keepValid(v, members, out);
  if (!recording) return;
  // Counts only: the widened set can hold every sample of the graph.
  if (record_pool_.size() <= recorded_) record_pool_.emplace_back();
  trace::RefinementStep& s = record_pool_[recorded_];
  s.step = static_cast<std::uint32_t>(recorded_++);
  s.direction = record_pool_[chosen].direction;
  s.ellipsoid = record_pool_[chosen].ellipsoid;
  s.resultant.clear();
  s.charges.clear();
  s.negatives = widened.negatives;
  s.positives = widened.positives;
  s.phi = widened.phi;
}

void NeighbourFinder::find(VertexId v, bool elliptical, std::vector<VertexId>& out,
                           trace::QueryEvent* rec, bool with_charges) {
  out.clear();
  const double* x = graph_.coordinates(v);
  const bool recording = rec != nullptr;
  if (rec) {
    rec->vertex = v;
    rec->centre.assign(x, x + n_);
    rec->k = static_cast<std::uint32_t>(k_);
    rec->elliptical = elliptical;
  }
  if (steps_.size() < params_.max_steps + 2) {
    steps_.resize(params_.max_steps + 2,
                  Step{nn::Metric::euclidean(n_), {}, 0, 0, 0, false, {}, 0});
  }
  recorded_ = 0;

  const bool with_invalid = elliptical && params_.invalid_charges;
  Step& first = ball(x, v, with_invalid);
  if (recording) recordStep(x, first, with_charges);
  const std::size_t chosen =
      elliptical && params_.force ? refine(x, v, with_invalid, recording, with_charges) : 0;
  if (rec) rec->chosen_step = static_cast<std::uint32_t>(chosen);

  if (elliptical && params_.widen_final_query && k_ > 0) {
    widenedNeighbours(x, v, chosen, with_invalid, recording, out);
  } else if (elliptical && params_.neighbour_set == NeighbourSet::kValidK) {
    gather(x, v, steps_[chosen].metric, false, k_, plain_neighbours_);
    keepValid(v, plain_neighbours_, out);
  } else {
    keepValid(v, steps_[chosen].members, out);
  }
  if (rec) {
    // The record borrows the pool's steps (moved, so their buffers travel along) until
    // reclaim() gives them back: charge lists keep their capacity from query to query.
    rec->steps.clear();
    for (std::size_t i = 0; i < recorded_; ++i) rec->steps.push_back(std::move(record_pool_[i]));
    rec->neighbours.assign(out.begin(), out.end());
  }
}

}  // namespace fdit::planners
