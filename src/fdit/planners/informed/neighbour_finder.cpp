#include "fdit/planners/informed/neighbour_finder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdit/force/charge_set.h"
#include "fdit/force/coulomb.h"
#include "fdit/force/search_shape.h"

namespace fdit::planners {
namespace {

// How many of the latest steps' sets bound the next search (squaredBoundFrom).
constexpr std::size_t kBoundSteps = 3;
// Up to this many blacklisted partners, keepValid scans the list for each member; beyond, a
// lookup each is cheaper.
constexpr std::size_t kFewBlackPartners = 16;

}  // namespace

NeighbourFinder::NeighbourFinder(SearchGraph& graph, const NeighbourParams& params,
                                 std::vector<double> goal)
    : graph_(graph),
      params_(params),
      goal_(std::move(goal)),
      n_(graph.dimension()),
      falloff_(params.falloff < 0 ? static_cast<double>(graph.dimension()) - 1 : params.falloff),
      base_(params.metric == BaseMetric::kPlanarArm
                ? nn::Metric::planarArm(nullptr, graph.dimension())
                : nn::Metric::euclidean(graph.dimension())),
      uses_forces_(params.search == NeighbourSearch::kElliptical && params.force),
      ones_(graph.dimension(), 1.0),
      v_(graph.dimension()),
      weights_(graph.dimension()),
      direction_(graph.dimension()),
      shape_direction_(graph.dimension()) {}

void NeighbourFinder::setNeighbourhood(const Neighbourhood& neighbourhood) {
  k_ = neighbourhood.k;
  radius_ = neighbourhood.radius;
  by_radius_ = neighbourhood.by_radius;
}

std::size_t NeighbourFinder::ellipticalCount() const {
  return by_radius_ && params_.elliptical_k == EllipticalCount::kRule ? 0 : k_;
}

nn::PointIndex& NeighbourFinder::validPool() {
  return params_.charge_pool == ChargePool::kAllDrawn ? graph_.drawnValidIndex()
                                                      : graph_.validIndex();
}

void NeighbourFinder::gatherCharges(const double* x, VertexId exclude, const nn::Metric& metric,
                                    bool with_invalid, std::size_t count,
                                    std::vector<nn::Neighbour>& out, double squared_bound) {
  nn::PointIndex& valid = validPool();
  nn::PointIndex& invalid = graph_.invalidIndex();
  const bool by_radius = count == 0;
  const bool total = params_.charge_count == ChargeCount::kTotal;
  if (!total && with_invalid) squared_bound = nn::PointIndex::kUnbounded;  // k valid ones needed
  if (by_radius) {
    valid.withinRadius(x, radius_, metric, out, exclude);
  } else {
    valid.nearest(x, count, metric, out, exclude, squared_bound);
  }
  if (!with_invalid || invalid.size() == 0) return;
  from_valid_.swap(out);
  if (by_radius) {
    invalid.withinRadius(x, radius_, metric, from_invalid_, exclude);
    nn::mergeNearest(from_valid_, from_invalid_, from_valid_.size() + from_invalid_.size(), out);
  } else if (total) {
    // The k nearest of the union are the k nearest of the two k-nearest lists, merged; an
    // invalid sample beyond the k-th valid one cannot be among them.
    if (from_valid_.size() == count) {
      squared_bound = std::min(squared_bound, from_valid_.back().squared_distance);
    }
    invalid.nearest(x, count, metric, from_invalid_, exclude, squared_bound);
    nn::mergeNearest(from_valid_, from_invalid_, count, out);
  } else {
    // Until `count` valid ones are in: every invalid sample ahead of the last valid one (all
    // of them when the pool has fewer valid samples). The radius is widened for rounding and
    // the exact order decides.
    const bool full = from_valid_.size() == count;
    const double reach = full ? std::sqrt(from_valid_.back().squared_distance) *
                                    (1 + 8 * std::numeric_limits<double>::epsilon())
                              : std::numeric_limits<double>::infinity();
    invalid.withinRadius(x, reach, metric, from_invalid_, exclude);
    if (full) {
      const nn::Neighbour last = from_valid_.back();
      from_invalid_.erase(
          std::find_if(from_invalid_.begin(), from_invalid_.end(),
                       [&](const nn::Neighbour& m) { return !nn::precedes(m, last); }),
          from_invalid_.end());
    }
    nn::mergeNearest(from_valid_, from_invalid_, from_valid_.size() + from_invalid_.size(), out);
  }
}

void NeighbourFinder::plainQuery(const double* x, VertexId exclude, std::size_t count,
                                 std::vector<nn::Neighbour>& out) {
  const nn::Metric euclidean = nn::Metric::euclidean(n_);
  if (count == 0) {
    graph_.validIndex().withinRadius(x, radius_, euclidean, out, exclude);
    return;
  }
  // OMPL's k nearest of a vertex hold the vertex itself: k - 1 others.
  graph_.validIndex().nearest(x, params_.k_includes_self ? count - 1 : count, euclidean, out,
                              exclude);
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

void NeighbourFinder::beginQuery(const double* x) {
  if (++query_stamp_ == 0) {  // wrapped: forget every sample's slot
    std::fill(charge_stamp_.begin(), charge_stamp_.end(), 0);
    query_stamp_ = 1;
  }
  charge_slots_ = 0;
  if (base_.kind() == nn::Metric::Kind::kPlanarArm) {
    query_joints_.resize(2 * n_);
    nn::planarArmJoints(x, n_, query_joints_.data(), query_joints_.data() + n_);
  }
}

const double* NeighbourFinder::armJoints(VertexId id) {
  // Samples never move: a sample's joints, once walked out, serve every later query.
  if (joints_known_.size() <= id) {
    joints_known_.resize(graph_.sampleCount(), 0);
    sample_joints_.resize(graph_.sampleCount() * 2 * n_);
  }
  double* j = sample_joints_.data() + std::size_t{id} * 2 * n_;
  if (!joints_known_[id]) {
    nn::planarArmJoints(graph_.coordinates(id), n_, j, j + n_);
    joints_known_[id] = 1;
  }
  return j;
}

double NeighbourFinder::offsetLength(const double* p, const double* x, double* offset) const {
  double d2 = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double o = p[i] - x[i];
    if (offset) offset[i] = o;
    d2 += o * o;
  }
  return std::sqrt(d2);
}

std::uint32_t NeighbourFinder::chargeSlot(const double* x, VertexId id) {
  if (charge_stamp_.size() <= id) {
    charge_stamp_.resize(graph_.sampleCount(), 0);
    charge_slot_of_.resize(graph_.sampleCount(), 0);
  }
  if (charge_stamp_[id] == query_stamp_) return charge_slot_of_[id];
  const std::uint32_t slot = charge_slots_++;
  charge_stamp_[id] = query_stamp_;
  charge_slot_of_[id] = slot;
  if (charge_offsets_.size() < charge_slots_ * n_) {
    charge_offsets_.resize(charge_slots_ * n_ * 2);
    charge_terms_.resize(charge_slots_ * 2);
    charge_memos_.resize(charge_slots_ * 4);
  }
  // As coulombForce computes them: the offset x_c - x and its length; with the arm's distance
  // as the falloff, that distance as Metric::distance(x, x_c) gives it.
  double* offset = charge_offsets_.data() + std::size_t{slot} * n_;
  force::ChargeTerm& t = charge_terms_[slot];
  t.distance = offsetLength(graph_.coordinates(id), x, offset);
  t.given_falloff = base_.kind() != nn::Metric::Kind::kEuclidean;
  if (t.given_falloff) {
    const double* j = armJoints(id);
    const double sum = nn::planarArmSum(query_joints_.data(), query_joints_.data() + n_, j, j + n_,
                                        base_.inverseScales(), n_);
    t.falloff_distance = std::sqrt(sum * sum);
  } else {
    t.falloff_distance = t.distance;
  }
  t.sign = graph_.isValidSample(id) ? 1 : -1;
  charge_memos_[2 * slot] = -1;  // no power computed yet
  return slot;
}

void NeighbourFinder::resultant(const double* x, Step& step, bool with_contributions) {
  if (step.has_force && !with_contributions) return;
  // The slots first (they may grow the arrays), then the terms that point into them.
  const std::size_t m = step.members.size();
  member_slots_.resize(m);
  for (std::size_t i = 0; i < m; ++i) member_slots_[i] = chargeSlot(x, step.members[i].id);
  terms_.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::uint32_t slot = member_slots_[i];
    terms_[i] = charge_terms_[slot];
    terms_[i].offset = charge_offsets_.data() + std::size_t{slot} * n_;
    terms_[i].power_memo = charge_memos_.data() + 2 * std::size_t{slot};
  }
  force::ForceOptions options;
  options.falloff = falloff_;
  options.goal = params_.goal_pull ? goal_.data() : nullptr;
  options.normalise = params_.normalise;
  step.force.resize(n_);
  if (with_contributions) contributions_.resize(m * n_);
  step.coherence = force::coulombForceOfTerms(x, n_, terms_.data(), m, options, step.force.data(),
                                              with_contributions ? contributions_.data() : nullptr)
                       .coherence;
  step.has_force = true;
}

nn::Metric NeighbourFinder::shape(const std::vector<double>& direction, double coherence,
                                  trace::Ellipsoid* out) {
  if (params_.ellipse == EllipseModel::kArm) {
    // Link i's scale is |F_i| as it is, no floor and no volume normalisation (only ranks are
    // asked of this metric). A zero component would weigh its link infinitely; the smallest
    // scale is kept at 1e-300 so that the weight stays finite (a measure-zero case).
    for (std::size_t i = 0; i < n_; ++i) {
      v_[i] = std::max(std::abs(direction[i]), 1e-300);
      if (params_.stretch == Stretch::kAcross) v_[i] = 1 / v_[i];
      weights_[i] = 1 / v_[i];
    }
    if (out) {
      out->model = "arm";
      out->v.assign(v_.begin(), v_.end());
      out->axis_direction.clear();
      out->along_scale = out->across_scale = 1;
    }
    return nn::Metric::planarArm(weights_.data(), n_);
  }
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
  // A planner that uses no force records none, unless asked (trace_forces); FDIT* records every
  // step's (the last one's is the only force computed for the record alone).
  const bool forces = uses_forces_ || params_.trace_forces;
  if (forces) {
    resultant(x, step, with_charges);
    out.resultant.assign(step.force.begin(), step.force.end());
  } else {
    out.resultant.clear();
  }
  if (!with_charges) {
    out.charges.clear();
    return;
  }
  // Resized, not cleared: the charges kept keep their force vectors' memory (clearing freed
  // one vector per charge per step, and allocating it again was most of a record's cost).
  const std::size_t m = step.members.size();
  out.charges.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    trace::Charge& c = out.charges[i];
    c.id = step.members[i].id;
    c.metric_distance = step.members[i].distance();
    if (forces) {
      // resultant() has just looked the members' charge terms up.
      const force::ChargeTerm& term = charge_terms_[member_slots_[i]];
      c.sign = term.sign;
      c.distance = term.distance;
      // A row of n doubles for nearly every charge of a full trace: a resize that keeps the
      // size and a copy the compiler inlines (assign's call was a third of filling a charge).
      c.force.resize(n_);
      std::copy_n(contributions_.data() + i * n_, n_, c.force.data());
    } else {
      // The same values without a charge term, which a search that uses no force never needs
      // (making them was three quarters of filling an eit record).
      c.sign = graph_.isValidSample(c.id) ? 1 : -1;
      c.distance = offsetLength(graph_.coordinates(c.id), x, nullptr);
      c.force.clear();
    }
  }
}

void NeighbourFinder::keepValid(VertexId v, const std::vector<nn::Neighbour>& members,
                                std::vector<VertexId>& out) {
  const bool v_goal = graph_.vertex(v).goal;
  // Mostly none of v's edges is blacklisted, and the few vertices that have any have a
  // handful: the hundreds of members of a radius query are checked against that list, not
  // looked up in the edge memory one by one.
  const EdgeMemory& edges = graph_.edges();
  const std::vector<VertexId>& black = edges.blacklistedPartners(v);
  const bool few_black = black.size() <= kFewBlackPartners;
  for (const auto& m : members) {
    // Charges from the pool of every drawn sample may have left the graph.
    if (!graph_.isValidSample(m.id) || !graph_.isAlive(m.id)) continue;
    if (v_goal && graph_.vertex(m.id).goal) continue;
    if (!black.empty()) {
      const bool blacklisted = few_black
                                   ? std::find(black.begin(), black.end(), m.id) != black.end()
                                   : edges.isBlacklisted(v, m.id);
      if (blacklisted) continue;
    }
    out.push_back(m.id);
  }
}

void NeighbourFinder::recordStep(const double* x, Step& step, bool with_charges) {
  if (record_pool_.size() <= recorded_) record_pool_.emplace_back();
  trace::RefinementStep& slot = record_pool_[recorded_];
  slot.step = static_cast<std::uint32_t>(recorded_++);
  record(x, step, direction_, ellipsoid_, with_charges, slot);
}

void NeighbourFinder::recordCounts(const Step& step, const std::vector<double>& direction,
                                   const trace::Ellipsoid& ellipsoid) {
  if (record_pool_.size() <= recorded_) record_pool_.emplace_back();
  trace::RefinementStep& s = record_pool_[recorded_];
  s.step = static_cast<std::uint32_t>(recorded_++);
  s.direction = direction;
  s.ellipsoid = ellipsoid;
  s.resultant.clear();
  s.charges.clear();
  s.negatives = step.negatives;
  s.positives = step.positives;
  s.phi = step.phi;
}

void NeighbourFinder::ballEllipsoid(bool elliptical) {
  ellipsoid_.model = elliptical && base_.kind() == nn::Metric::Kind::kPlanarArm ? "arm" : "axis";
  ellipsoid_.v.assign(ones_.begin(), ones_.end());
  ellipsoid_.axis_direction.clear();
}

NeighbourFinder::Step& NeighbourFinder::firstStep(const double* x, VertexId v, bool elliptical,
                                                  bool with_invalid) {
  // The paper's initial force direction of all ones: the ball, as the metric itself (the
  // Euclidean one unless `metric` says otherwise), so that a search that never refines finds
  // exactly what EIT*'s plain k-NN finds.
  direction_.assign(ones_.begin(), ones_.end());
  Step& step = steps_[0];
  ballEllipsoid(elliptical);
  if (elliptical) {
    step.metric = base_;
    gatherCharges(x, v, step.metric, with_invalid, ellipticalCount(), step.members);
  } else {
    step.metric = nn::Metric::euclidean(n_);
    plainQuery(x, v, plainCount(), step.members);
  }
  score(step);
  return step;
}

NeighbourFinder::Outcome NeighbourFinder::refine(const double* x, VertexId v, bool with_invalid,
                                                 bool recording, bool with_charges) {
  Outcome outcome;
  std::size_t taken = 1;
  Step* current = &steps_[0];
  const bool authors = params_.stop_rule == StopRule::kAuthors;
  while (current->phi >= params_.phi_max && taken <= params_.max_steps) {
    if (should_stop_ && should_stop_()) break;  // the time is up: keep the step reached
    // The previous set's resultant shapes the next ellipsoid.
    resultant(x, *current, false);
    direction_.assign(current->force.begin(), current->force.end());
    Step& next = steps_[taken];
    next.metric = shape(direction_, current->coherence, recording ? &ellipsoid_ : nullptr);
    if (const Step* seen = followerOfSame(*current, taken - 1)) {
      // A cycle: an earlier step had these very members, so it had this force and metric,
      // and the step after it found what this search would find.
      next.members = seen->members;
    } else {
      gatherCharges(x, v, next.metric, with_invalid, ellipticalCount(), next.members,
                    squaredBoundFrom(x, taken, next.metric));
    }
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
    if (authors && rose && taken == 2) {  // the first refinement made it worse: plain k-NN
      outcome.plain_fallback = true;
      return outcome;
    }
    outcome.chosen = taken - 1;
    if (repeated || (authors && rose)) break;  // authors: a later rise keeps the risen step
  }
  if (params_.keep == KeepRule::kBest) {
    outcome.chosen = 0;
    for (std::size_t s = 1; s < taken; ++s) {
      if (steps_[s].phi < steps_[outcome.chosen].phi) outcome.chosen = s;
    }
  }
  return outcome;
}

const NeighbourFinder::Step* NeighbourFinder::followerOfSame(const Step& current,
                                                             std::size_t index) const {
  // Step 0 is skipped unless it was an elliptical search of the same kind as the refinement's
  // (it always is here: refine() runs only for elliptical queries).
  for (std::size_t j = 0; j < index; ++j) {
    if (sameMembers(steps_[j], current)) return &steps_[j + 1];
  }
  return nullptr;
}

double NeighbourFinder::squaredBoundFrom(const double* x, std::size_t steps,
                                         const nn::Metric& metric) {
  // Every sample of the earlier steps' sets is in the same pools, and the k-th smallest of
  // their distances under the new metric bounds the new k-th from above; the more of them,
  // the tighter (the new set shares members with the last few), but each costs a distance:
  // the last kBoundSteps sets measured best (instructions on RR-R4 and RR-R16: 1 step 5 %
  // more than 3, every step 1 % more). Only a search by count with a whole set.
  const std::size_t k = ellipticalCount();
  if (k == 0 || steps_[steps - 1].members.size() < k) return nn::PointIndex::kUnbounded;
  if (seen_stamp_.size() < graph_.sampleCount()) seen_stamp_.resize(graph_.sampleCount(), 0);
  if (++stamp_ == 0) {  // wrapped: forget every mark
    std::fill(seen_stamp_.begin(), seen_stamp_.end(), 0);
    stamp_ = 1;
  }
  bound_distances_.clear();
  for (std::size_t s = steps > kBoundSteps ? steps - kBoundSteps : 0; s < steps; ++s) {
    for (const auto& m : steps_[s].members) {
      if (seen_stamp_[m.id] == stamp_) continue;
      seen_stamp_[m.id] = stamp_;
      // The kernels' order of operands (point, query): the same value bit for bit.
      bound_distances_.push_back(metric.squaredDistance(graph_.coordinates(m.id), x));
    }
  }
  std::nth_element(bound_distances_.begin(),
                   bound_distances_.begin() + static_cast<std::ptrdiff_t>(k - 1),
                   bound_distances_.end());
  // A hair wider, so that the bound would hold even if a rounding differed.
  return bound_distances_[k - 1] * (1 + 8 * std::numeric_limits<double>::epsilon());
}

void NeighbourFinder::plainFallback(const double* x, VertexId v, bool recording,
                                    std::vector<VertexId>& out) {
  Step& plain = steps_[params_.max_steps + 1];
  plain.metric = nn::Metric::euclidean(n_);
  plainQuery(x, v, ellipticalCount(), plain.members);
  score(plain);
  keepValid(v, plain.members, out);
  if (!recording) return;
  // Counts only, shown as the Euclidean ball it is.
  trace::Ellipsoid ball;
  ball.model = "axis";
  ball.v.assign(ones_.begin(), ones_.end());
  ball.radius = plain.members.empty() ? 0.0 : plain.members.back().distance();
  recordCounts(plain, ones_, ball);
}

void NeighbourFinder::widenedNeighbours(const double* x, VertexId v, std::size_t chosen,
                                        bool with_invalid, bool recording,
                                        std::vector<VertexId>& out) {
  // The authors' final query: far more samples under the kept metric, then only those that are
  // also among the plain k nearest valid samples.
  const std::size_t k = ellipticalCount();
  const double wide =
      std::ceil(std::pow(static_cast<double>(k), std::log2(static_cast<double>(n_))));
  const std::size_t k_wide =
      static_cast<std::size_t>(std::min(wide, static_cast<double>(graph_.sampleCount())));
  Step& widened = steps_[params_.max_steps + 1];
  widened.metric = steps_[chosen].metric;
  plainQuery(x, v, k, plain_neighbours_);
  if (!recording && widenedHoldsEveryValid(v, k_wide, with_invalid)) {
    // Only the valid members count, and every one of the pool is among them (k^(log2 n)
    // exceeds the pool in high dimensions): the plain neighbours in the pool, in the kept
    // metric's order, are the answer, with no search over the pool.
    auto& members = widened.members;
    members.clear();
    for (const auto& m : plain_neighbours_) {
      if (m.id == v || !validPool().contains(m.id)) continue;
      // The kernels' order of operands (point, query): the distances they would give.
      members.push_back({m.id, widened.metric.squaredDistance(graph_.coordinates(m.id), x)});
    }
    std::sort(members.begin(), members.end(), nn::precedes);
    keepValid(v, members, out);
    return;
  }
  // Unrecorded, the counts of invalid members are not needed, and with charge_count=k_valid
  // they do not change which valid ones are in.
  const bool invalid_needed =
      with_invalid && (recording || params_.charge_count == ChargeCount::kTotal);
  gatherCharges(x, v, widened.metric, invalid_needed, k_wide, widened.members);
  score(widened);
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
  // Counts only: the widened set can hold every sample of the graph.
  if (recording) {
    // Grown first: the slot's source is another slot of the same pool.
    if (record_pool_.size() <= recorded_) record_pool_.emplace_back();
    recordCounts(widened, record_pool_[chosen].direction, record_pool_[chosen].ellipsoid);
  }
}

bool NeighbourFinder::widenedHoldsEveryValid(VertexId v, std::size_t k_wide, bool with_invalid) {
  nn::PointIndex& valid = validPool();
  std::size_t pool = valid.size() - (valid.contains(v) ? 1 : 0);
  if (with_invalid && params_.charge_count == ChargeCount::kTotal) {
    // The k nearest of both kinds: every valid one is in only if every sample is.
    nn::PointIndex& invalid = graph_.invalidIndex();
    pool += invalid.size() - (invalid.contains(v) ? 1 : 0);
  }
  return pool <= k_wide;
}

void NeighbourFinder::find(VertexId v, bool elliptical, std::vector<VertexId>& out,
                           trace::QueryEvent* rec, bool with_charges) {
  out.clear();
  const double* x = graph_.coordinates(v);
  const bool recording = rec != nullptr;
  if (rec) {
    rec->vertex = v;
    rec->centre.assign(x, x + n_);
    rec->k = static_cast<std::uint32_t>(elliptical ? ellipticalCount() : plainCount());
    rec->elliptical = elliptical;
  }
  if (steps_.size() < params_.max_steps + 2) {
    steps_.resize(params_.max_steps + 2,
                  Step{nn::Metric::euclidean(n_), {}, 0, 0, 0, false, {}, 0});
  }
  recorded_ = 0;
  beginQuery(x);

  const bool with_invalid = elliptical && params_.invalid_charges;
  Step& first = firstStep(x, v, elliptical, with_invalid);
  if (recording) recordStep(x, first, with_charges);
  const Outcome outcome =
      elliptical && params_.force ? refine(x, v, with_invalid, recording, with_charges) : Outcome{};
  std::size_t chosen = outcome.chosen;

  if (outcome.plain_fallback) {
    chosen = recorded_;  // the record slot the fallback fills
    plainFallback(x, v, recording, out);
  } else if (elliptical && params_.widen_final_query && ellipticalCount() > 0) {
    widenedNeighbours(x, v, chosen, with_invalid, recording, out);
  } else if (elliptical && params_.neighbour_set == NeighbourSet::kValidK) {
    const nn::Metric& kept = steps_[chosen].metric;
    if (ellipticalCount() == 0) {
      graph_.validIndex().withinRadius(x, radius_, kept, plain_neighbours_, v);
    } else {
      graph_.validIndex().nearest(x, ellipticalCount(), kept, plain_neighbours_, v);
    }
    keepValid(v, plain_neighbours_, out);
  } else {
    keepValid(v, steps_[chosen].members, out);
  }
  if (rec) {
    rec->chosen_step = static_cast<std::uint32_t>(chosen);
    // The record borrows the pool's steps (moved, so their buffers travel along) until
    // reclaim() gives them back: charge lists keep their capacity from query to query.
    rec->steps.clear();
    for (std::size_t i = 0; i < recorded_; ++i) rec->steps.push_back(std::move(record_pool_[i]));
    rec->neighbours.assign(out.begin(), out.end());
  }
}

}  // namespace fdit::planners
