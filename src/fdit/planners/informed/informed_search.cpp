#include "fdit/planners/informed/informed_search.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "fdit/force/rgg_parameters.h"

namespace fdit::planners {

InformedSearch::InformedSearch(SearchContext& context, const CoreParams& core,
                               const NeighbourParams& neighbours, std::size_t dimension,
                               std::vector<double> goal_for_pull)
    : ctx_(context),
      core_(core),
      nbr_(neighbours),
      graph_(dimension, core.nn_index),
      finder_(graph_, neighbours, std::move(goal_for_pull)),
      suboptimality_(core.suboptimality_factor),
      sparse_checks_(core.initial_sparse_checks),
      probe_(dimension) {
  if (keepsEveryDrawnSample()) graph_.keepEveryDrawnSample();
  finder_.setStopCheck([this] { return ctx_.shouldStop(); });
}

bool InformedSearch::keepsEveryDrawnSample() const {
  return nbr_.search == NeighbourSearch::kElliptical && nbr_.charge_pool == ChargePool::kAllDrawn;
}

void InformedSearch::updateNeighbourhood(double measure) {
  const std::size_t q = graph_.aliveValidCount();
  const std::size_t n = graph_.dimension();
  Neighbourhood nh{0, 0, !core_.use_k_nearest};
  // k also where only the elliptical search counts by it (elliptical_k=always).
  if (core_.use_k_nearest || nbr_.elliptical_k == EllipticalCount::kAlways) {
    nh.k = force::nearestCount(q, n, core_.rewire_factor, core_.k_constant);
  }
  if (nh.by_radius) nh.radius = force::connectionRadius(q, n, core_.rewire_factor, measure);
  finder_.setNeighbourhood(nh);
}

void InformedSearch::addStart(const double* x) {
  const VertexId id = graph_.addSample(x, true, false);
  graph_.markStart(id);
  ++counters_.samples;
}

void InformedSearch::addGoal(const double* x) {
  const VertexId id = graph_.addSample(x, true, false);
  graph_.markGoal(id);
  ++counters_.samples;
}

const SearchCounters& InformedSearch::counters() const {
  return counters_;
}

std::uint64_t InformedSearch::segments(double length) const {
  return std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(length / ctx_.segmentLength())));
}

std::uint64_t InformedSearch::edgeEffort(VertexId s, VertexId t, double length) const {
  const EdgeMemory::Memo memo = graph_.edges().memo(s, t);
  if (memo.whitelisted()) return 0;
  const std::uint64_t full = segments(length), done = memo.checks;
  return full > done ? full - done : 0;
}

// ---------------------------------------------------------------------------------------------
// Running

void InformedSearch::initialise() {
  initialised_ = true;
  for (VertexId s : graph_.starts()) {
    for (VertexId g : graph_.goals()) {
      min_possible_cost_ = std::min(min_possible_cost_, graph_.distance(s, g));
    }
  }
  const double unit = ctx_.segmentLength();
  for (VertexId v : graph_.starts()) graph_.initialiseBounds(v, unit);
  for (VertexId v : graph_.goals()) graph_.initialiseBounds(v, unit);
  updateNeighbourhood(ctx_.informedMeasure(kInfinity));
  if (observer_) {
    trace::BatchEvent e;
    e.batch = 0;
    e.informed_measure = ctx_.informedMeasure(kInfinity);
    e.k = static_cast<std::uint32_t>(finder_.k());
    e.radius = finder_.radius();
    for (VertexId id = 0; id < graph_.sampleCount(); ++id) {
      const double* x = graph_.coordinates(id);
      e.added.push_back({id, std::vector<double>(x, x + graph_.dimension()), true});
    }
    e.wall_time = ctx_.wallTime();
    observer_->onBatch(e);
  }
  restartReverse();
  clearForwardQueue();
  for (VertexId s : graph_.starts()) expandIntoForwardQueue(s, kNoVertex);
}

std::string InformedSearch::run() {
  if (!initialised_) initialise();
  stop_reason_.clear();
  while (true) {
    if (ctx_.shouldStop()) {
      stop_reason_ = "time limit";
      break;
    }
    if (!(min_possible_cost_ < solution_cost_)) {
      stop_reason_ = "optimal";
      break;
    }
    iterate();
    if (!stop_reason_.empty()) break;
  }
  if (observer_) {
    trace::EndEvent e;
    e.iteration = counters_.iterations;
    e.batch = counters_.batches;
    e.reason = stop_reason_;
    e.wall_time = ctx_.wallTime();
    e.samples = counters_.samples;
    e.invalid_samples = counters_.invalid_samples;
    e.queries = counters_.queries;
    e.refinement_steps = finder_.refinementSteps();
    e.state_checks = counters_.state_checks;
    e.edge_checks = counters_.edge_checks;
    e.best_cost = solution_cost_;
    observer_->onEnd(e);
  }
  return stop_reason_;
}

void InformedSearch::iterate() {
  if (continueReverse()) {
    iterateReverse();
  } else if (continueForward()) {
    iterateForward();
  } else {
    improveApproximation();
  }
  ++counters_.iterations;
}

bool InformedSearch::continueForward() const {
  return !forward_.empty() && forward_.minLowerBound() < solution_cost_;
}

bool InformedSearch::continueReverse() {
  if (reverse_.empty()) return false;
  if (forward_.empty()) return core_.reverse_when_forward_empty;
  // The reverse search may pause when (1) the best forward edge leads to a closed vertex and
  // the forward search's bound is already below the reverse search's, (2) every forward edge
  // leads to a closed vertex, or (3) effort comes first and the best edge reaches the reverse
  // tree (EIT*'s three conditions).
  const Edge best = forward_.front(suboptimality());
  const bool c1 = closed(best.target) && forward_.minLowerBound() < reverse_.minSolutionCost();
  assert(open_targets_ == countOpenTargets());
  const bool c2 = open_targets_ == 0;
  const bool c3 = std::isinf(suboptimality()) && graph_.vertex(best.target).inReverseTree();
  return !(c1 || c2 || c3);
}

// ---------------------------------------------------------------------------------------------
// Neighbours and expansion

const std::vector<VertexId>& InformedSearch::neighbours(VertexId v, bool reverse) {
  Vertex& vx = graph_.vertex(v);
  // Without reverse_elliptical the reverse search asks the plain query: into a list of its
  // own (per_search), or into the one list, whichever search comes first (shared).
  const bool plain_reverse =
      reverse && nbr_.search == NeighbourSearch::kElliptical && !nbr_.reverse_elliptical;
  const bool separate = plain_reverse && nbr_.neighbour_cache == NeighbourCache::kPerSearch;
  std::uint64_t& tag = separate ? vx.reverse_neighbours_tag : vx.neighbours_tag;
  std::vector<VertexId>& cache = separate ? vx.reverse_neighbours : vx.neighbours;
  if (tag != graph_.tag()) {
    const bool elliptical = nbr_.search == NeighbourSearch::kElliptical && !plain_reverse;
    trace::QueryEvent* rec = observer_ ? &query_record_ : nullptr;
    finder_.find(v, elliptical, cache, rec, observer_ && observer_->wantsCharges());
    tag = graph_.tag();
    if (rec) {
      rec->iteration = counters_.iterations;
      rec->batch = counters_.batches;
      rec->query = counters_.queries;
      observer_->onQuery(*rec);
      finder_.reclaim(*rec);
    }
    ++counters_.queries;
  }
  return cache;
}

const std::vector<VertexId>& InformedSearch::expand(VertexId v, bool reverse) {
  expansion_ = neighbours(v, reverse);
  const Vertex& vx = graph_.vertex(v);
  auto addUnique = [&](VertexId u) {
    if (u != kNoVertex && std::find(expansion_.begin(), expansion_.end(), u) == expansion_.end()) {
      expansion_.push_back(u);
    }
  };
  if (vx.inForwardTree()) {
    addUnique(vx.forward_parent);
    for (VertexId c : vx.forward_children) addUnique(c);
  }
  if (vx.inReverseTree()) {
    addUnique(vx.reverse_parent);
    for (VertexId c : vx.reverse_children) addUnique(c);
  }
  return expansion_;
}

// ---------------------------------------------------------------------------------------------
// Forward queue bookkeeping

ForwardKeys InformedSearch::forwardKeys(VertexId s, VertexId t) const {
  const Vertex& sv = graph_.vertex(s);
  const Vertex& tv = graph_.vertex(t);
  const double length = graph_.distance(s, t);
  return {sv.cost_to_come + length + tv.admissible_cost_to_go,
          addEffort(tv.estimated_effort_to_go, edgeEffort(s, t, length))};
}

void InformedSearch::queueForward(VertexId s, VertexId t) {
  const Edge e{s, t};
  if (!forward_.contains(e)) {
    graph_.vertex(t).forward_queue_sources.push_back(s);
    if (!closed(t)) ++open_targets_;
  }
  forward_.insertOrUpdate(e, forwardKeys(s, t));
}

Edge InformedSearch::popForward() {
  const Edge e = forward_.pop(suboptimality());
  auto& sources = graph_.vertex(e.target).forward_queue_sources;
  const auto at = std::find(sources.begin(), sources.end(), e.source);
  if (at != sources.end()) sources.erase(at);
  if (!closed(e.target)) {
    assert(open_targets_ > 0);
    --open_targets_;
  }
  return e;
}

void InformedSearch::clearForwardQueue() {
  for (const Edge& e : forward_.edges()) graph_.vertex(e.target).forward_queue_sources.clear();
  forward_.clear();
  open_targets_ = 0;
}

std::uint64_t InformedSearch::countOpenTargets() const {
  std::uint64_t open = 0;
  for (const Edge& e : forward_.edges()) open += closed(e.target) ? 0 : 1;
  return open;
}

void InformedSearch::rekeyForwardQueue() {
  for (const Edge& e : forward_.edges())
    forward_.updateIfQueued(e, forwardKeys(e.source, e.target));
}

void InformedSearch::expandIntoForwardQueue(VertexId v, VertexId except) {
  if (graph_.vertex(v).goal) return;
  for (VertexId t : expand(v, false)) {
    if (t != except) queueForward(v, t);
  }
}

void InformedSearch::closeVertex(VertexId v) {
  Vertex& vx = graph_.vertex(v);
  if (vx.closed_tag == reverse_tag_) return;
  vx.closed_tag = reverse_tag_;
  assert(open_targets_ >= vx.forward_queue_sources.size());
  open_targets_ -= vx.forward_queue_sources.size();
}

// ---------------------------------------------------------------------------------------------
// Reverse search

ReverseKeys InformedSearch::reverseKeys(VertexId s, VertexId t) const {
  double length = 0;
  ReverseKeys keys = reverseCosts(s, t, length);
  addReverseEffort(s, t, length, keys);
  return keys;
}

ReverseKeys InformedSearch::reverseCosts(VertexId s, VertexId t, double& length) const {
  const Vertex& sv = graph_.vertex(s);
  const Vertex& tv = graph_.vertex(t);
  length = graph_.distance(t, s);
  const double to_go = sv.admissible_cost_to_go + length;
  return {to_go + tv.lb_cost_to_come, to_go, kInfiniteEffort};
}

void InformedSearch::addReverseEffort(VertexId s, VertexId t, double length,
                                      ReverseKeys& keys) const {
  keys.effort =
      addEffort(addEffort(graph_.vertex(s).estimated_effort_to_go, edgeEffort(s, t, length)),
                graph_.vertex(t).lb_effort_to_come);
}

void InformedSearch::restartReverse() {
  reverse_.clear();
  for (VertexId v : reverse_touched_) {
    Vertex& vx = graph_.vertex(v);
    vx.reverse_parent = kNoVertex;
    vx.reverse_children.clear();
    vx.admissible_cost_to_go = vx.estimated_cost_to_go = kInfinity;
    vx.estimated_effort_to_go = kInfiniteEffort;
  }
  reverse_touched_.clear();
  ++reverse_tag_;  // every vertex is open again
  ++counters_.reverse_restarts;
  open_targets_ = forward_.size();
  for (VertexId g : graph_.goals()) {
    Vertex& gx = graph_.vertex(g);
    gx.admissible_cost_to_go = gx.estimated_cost_to_go = 0;
    gx.estimated_effort_to_go = 0;
    reverse_touched_.push_back(g);
  }
  for (VertexId g : graph_.goals()) {
    for (VertexId t : expand(g, true)) reverse_.insertOrUpdate({g, t}, reverseKeys(g, t));
  }
}

void InformedSearch::iterateReverse() {
  const Edge e = reverse_.pop();
  const VertexId s = e.source, t = e.target;
  closeVertex(s);
  Vertex& tv = graph_.vertex(t);
  auto expandTarget = [&](bool filter_by_solution) {
    bool any = false;
    for (VertexId u : expand(t, true)) {
      if (u == s) continue;
      double length = 0;
      ReverseKeys k = reverseCosts(t, u, length);
      if (filter_by_solution && std::isfinite(solution_cost_) &&
          !(k.solution_cost <= solution_cost_)) {
        continue;
      }
      addReverseEffort(t, u, length, k);
      reverse_.insertOrUpdate({t, u}, k);
      any = true;
    }
    if (!any) closeVertex(t);
  };

  if (tv.reverse_parent == s) {  // already in the reverse tree: a freebie
    expandTarget(false);
    return;
  }
  if (!couldBeValid(s, t)) return;
  const Vertex& sv = graph_.vertex(s);
  const double edge_cost = graph_.distance(s, t);
  if (!(sv.admissible_cost_to_go + edge_cost < tv.admissible_cost_to_go)) return;

  if (tv.reverse_parent != kNoVertex) {
    auto& siblings = graph_.vertex(tv.reverse_parent).reverse_children;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), t), siblings.end());
  } else if (!tv.goal) {
    reverse_touched_.push_back(t);
  }
  tv.reverse_parent = s;
  graph_.vertex(s).reverse_children.push_back(t);
  tv.admissible_cost_to_go = sv.admissible_cost_to_go + edge_cost;
  tv.estimated_cost_to_go = std::min(tv.estimated_cost_to_go, sv.estimated_cost_to_go + edge_cost);
  tv.estimated_effort_to_go = std::min(
      tv.estimated_effort_to_go, addEffort(sv.estimated_effort_to_go, edgeEffort(s, t, edge_cost)));
  // Forward edges into t are keyed by t's heuristics.
  for (VertexId src : tv.forward_queue_sources)
    forward_.updateIfQueued({src, t}, forwardKeys(src, t));
  expandTarget(true);
}

// ---------------------------------------------------------------------------------------------
// Forward search

void InformedSearch::iterateForward() {
  const Edge e = popForward();
  const VertexId s = e.source, t = e.target;
  Vertex& tv = graph_.vertex(t);
  if (tv.forward_parent == s) {  // already in the tree: a freebie, expand on
    expandIntoForwardQueue(t, kNoVertex);
    return;
  }
  const Vertex& sv = graph_.vertex(s);
  const double edge_cost = graph_.distance(s, t);
  if (!(sv.cost_to_come + edge_cost < tv.cost_to_come)) return;  // cannot improve the tree

  if (!isValid(s, t)) {
    const bool in_reverse_tree = sv.reverse_parent == t || tv.reverse_parent == s;
    if (in_reverse_tree) {
      // The reverse search relied on this edge: check more densely and search again.
      sparse_checks_ = 2 * sparse_checks_ + 1;
      restartReverse();
      rekeyForwardQueue();
    }
    return;
  }
  const double cost = sv.cost_to_come + edge_cost;
  if (!(cost < tv.cost_to_come && cost + tv.admissible_cost_to_go < solution_cost_)) return;
  setForwardParent(t, s, edge_cost);
  if (tv.goal) {
    updateSolution(t);
  } else {
    expandIntoForwardQueue(t, s);
  }
}

void InformedSearch::setForwardParent(VertexId child, VertexId parent, double edge_cost) {
  Vertex& cv = graph_.vertex(child);
  const VertexId old_parent = cv.forward_parent;
  if (old_parent != kNoVertex) {
    auto& siblings = graph_.vertex(old_parent).forward_children;
    siblings.erase(std::remove(siblings.begin(), siblings.end(), child), siblings.end());
  }
  cv.forward_parent = parent;
  cv.forward_edge_cost = edge_cost;
  cv.cost_to_come = graph_.vertex(parent).cost_to_come + edge_cost;
  graph_.vertex(parent).forward_children.push_back(child);
  if (observer_) {
    emitTree(
        old_parent == kNoVertex ? trace::TreeEvent::Kind::kAdd : trace::TreeEvent::Kind::kRewire,
        counters_.batches, parent, child, old_parent, edge_cost, cv.cost_to_come);
  }
  // The descendants' costs follow; goals among them may now hold a better solution.
  std::vector<VertexId> stack(cv.forward_children.begin(), cv.forward_children.end());
  while (!stack.empty()) {
    const VertexId u = stack.back();
    stack.pop_back();
    Vertex& ux = graph_.vertex(u);
    ux.cost_to_come = graph_.vertex(ux.forward_parent).cost_to_come + ux.forward_edge_cost;
    forward_.updateIfQueued({ux.forward_parent, u}, forwardKeys(ux.forward_parent, u));
    if (ux.goal) updateSolution(u);
    stack.insert(stack.end(), ux.forward_children.begin(), ux.forward_children.end());
  }
}

void InformedSearch::emitTree(trace::TreeEvent::Kind kind, std::uint32_t batch, VertexId parent,
                              VertexId child, VertexId old_parent, double edge_cost,
                              double cost_to_come) {
  tree_record_.iteration = counters_.iterations;
  tree_record_.batch = batch;
  tree_record_.kind = kind;
  tree_record_.parent = parent;
  tree_record_.child = child;
  tree_record_.old_parent = old_parent;
  tree_record_.edge_cost = edge_cost;
  tree_record_.cost_to_come = cost_to_come;
  observer_->onTree(tree_record_);
}

void InformedSearch::updateSolution(VertexId goal) {
  const double cost = graph_.vertex(goal).cost_to_come;
  if (!(cost < solution_cost_)) return;
  const bool first = !std::isfinite(solution_cost_);
  solution_cost_ = cost;
  std::vector<VertexId> path;
  for (VertexId v = goal; v != kNoVertex; v = graph_.vertex(v).forward_parent) path.push_back(v);
  std::reverse(path.begin(), path.end());
  if (std::isinf(suboptimality_)) suboptimality_ = 1.0;  // EIT*: effort first only until solved
  ctx_.onSolution(path, cost, graph_);
  if (observer_) {
    trace::SolutionEvent e;
    e.iteration = counters_.iterations;
    e.batch = counters_.batches;
    e.wall_time = ctx_.wallTime();
    e.cost = cost;
    e.first = first;
    e.path = path;
    observer_->onSolution(e);
  }
}

// ---------------------------------------------------------------------------------------------
// Collision checking

bool InformedSearch::isValid(VertexId s, VertexId t) {
  EdgeMemory& memo = graph_.edges();
  const EdgeMemory::Memo known = memo.memo(s, t);
  if (known.whitelisted()) return true;
  if (known.blacklisted()) return false;
  ++counters_.edge_checks;
  // Check from the tree side: the motion checker assumes its first state is valid.
  if (ctx_.isMotionValid(graph_.coordinates(s), graph_.coordinates(t))) {
    memo.whitelist(s, t);
    return true;
  }
  registerInvalid(s, t);
  return false;
}

bool InformedSearch::couldBeValid(VertexId s, VertexId t) {
  EdgeMemory& memo = graph_.edges();
  const EdgeMemory::Memo known = memo.memo(s, t);
  if (known.whitelisted()) return true;
  if (known.blacklisted()) return false;
  const std::uint64_t full = segments(graph_.distance(s, t));
  const std::uint64_t count = std::min<std::uint64_t>(sparse_checks_ + 1, full);
  // A sparse check as dense as the full resolution is the full check.
  if (count == full) return isValid(s, t);
  const std::uint64_t done = known.checks;
  // States j / count for j = 1 .. count-1, middle first (EIT*'s order). Those a coarser level
  // already tested are skipped: levels 2m+1 contain level m's states.
  const double* a = graph_.coordinates(s);
  const double* b = graph_.coordinates(t);
  std::uint64_t tested = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges{{1, count - 1}};
  for (std::size_t r = 0; r < ranges.size(); ++r) {
    const auto [lo, hi] = ranges[r];
    const std::uint64_t mid = (lo + hi) / 2;
    ++tested;
    if (tested > done) {
      const double u = static_cast<double>(mid) / static_cast<double>(count);
      for (std::size_t i = 0; i < probe_.size(); ++i) probe_[i] = a[i] + u * (b[i] - a[i]);
      ++counters_.state_checks;
      if (!ctx_.isStateValid(probe_.data())) {
        registerInvalid(s, t);
        return false;
      }
    }
    if (lo < mid) ranges.emplace_back(lo, mid - 1);
    if (mid < hi) ranges.emplace_back(mid + 1, hi);
  }
  memo.setPerformedChecks(s, t, tested);
  return true;
}

void InformedSearch::registerInvalid(VertexId s, VertexId t) {
  graph_.edges().blacklist(s, t);
  for (const auto& [a, b] : {std::pair{s, t}, std::pair{t, s}}) {
    Vertex& ax = graph_.vertex(a);
    ax.neighbours.erase(std::remove(ax.neighbours.begin(), ax.neighbours.end(), b),
                        ax.neighbours.end());
    ax.reverse_neighbours.erase(
        std::remove(ax.reverse_neighbours.begin(), ax.reverse_neighbours.end(), b),
        ax.reverse_neighbours.end());
  }
  if (observer_) {
    emitTree(trace::TreeEvent::Kind::kInvalidEdge, counters_.batches, s, t, kNoVertex,
             graph_.distance(s, t), kInfinity);
  }
}

// ---------------------------------------------------------------------------------------------
// Batches

void InformedSearch::improveApproximation() {
  if (core_.max_batches != 0 && counters_.batches >= core_.max_batches) {
    stop_reason_ = "batch limit";
    return;
  }
  const std::size_t n = graph_.dimension();
  const bool keep_invalid = nbr_.search == NeighbourSearch::kElliptical && nbr_.invalid_charges;
  // Draw until the batch has its valid samples; the invalid ones drawn on the way are FDIT*'s
  // charges. A batch interrupted by the clock stays pending for the next call.
  while (pending_valid_count_ < core_.batch_size) {
    if (ctx_.shouldStop()) return;
    const std::size_t at = pending_coords_.size();
    pending_coords_.resize(at + n);
    double* x = &pending_coords_[at];
    if (!ctx_.sampleInformed(x, solution_cost_)) {
      pending_coords_.resize(at);
      continue;
    }
    ++counters_.samples;
    ++counters_.state_checks;
    const bool valid = ctx_.isStateValid(x);
    if (!valid) ++counters_.invalid_samples;
    if ((!valid && !keep_invalid) || graph_.canBePruned(x, solution_cost_)) {
      pending_coords_.resize(at);
      continue;
    }
    pending_valid_.push_back(valid ? 1 : 0);
    if (valid) ++pending_valid_count_;
  }

  const auto pruned = core_.pruning ? graph_.prune(solution_cost_) : SearchGraph::PruneResult{};
  trace::BatchEvent event;
  if (observer_) {
    event.pruned = pruned.samples;
    for (const auto& [parent, child] : pruned.edges) {
      emitTree(trace::TreeEvent::Kind::kPrune, counters_.batches + 1, parent, child, kNoVertex, 0,
               kInfinity);
    }
  }
  const double unit = ctx_.segmentLength();
  if (observer_) event.added.reserve(pending_valid_.size());
  for (std::size_t i = 0; i < pending_valid_.size(); ++i) {
    const double* x = &pending_coords_[i * n];
    const bool valid = pending_valid_[i] != 0;
    const VertexId id = graph_.addSample(x, valid, keep_invalid);
    if (valid) {
      if (ctx_.isInGoalRegion(x)) graph_.markGoal(id);
      graph_.initialiseBounds(id, unit);
      if (keepsEveryDrawnSample()) graph_.retainAsCharge(id);
    }
    if (observer_) event.added.push_back({id, std::vector<double>(x, x + n), valid});
  }
  pending_coords_.clear();
  pending_valid_.clear();
  pending_valid_count_ = 0;

  ++counters_.batches;
  const double measure = ctx_.informedMeasure(solution_cost_);
  updateNeighbourhood(measure);
  graph_.bumpTag();
  if (observer_) {
    event.iteration = counters_.iterations;
    event.batch = counters_.batches;
    event.informed_measure = measure;
    event.best_cost = solution_cost_;
    event.k = static_cast<std::uint32_t>(finder_.k());
    event.radius = finder_.radius();
    event.wall_time = ctx_.wallTime();
    observer_->onBatch(event);
  }

  sparse_checks_ = core_.initial_sparse_checks;
  clearForwardQueue();
  restartReverse();
  for (VertexId s : graph_.starts()) expandIntoForwardQueue(s, kNoVertex);
}

}  // namespace fdit::planners
