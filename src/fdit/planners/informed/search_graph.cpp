#include "fdit/planners/informed/search_graph.h"

#include <algorithm>
#include <cmath>

namespace fdit::planners {

SearchGraph::SearchGraph(std::size_t dimension, nn::Structure structure)
    : dimension_(dimension),
      valid_index_(dimension, structure),
      invalid_index_(dimension, structure),
      drawn_valid_index_(dimension, structure) {}

VertexId SearchGraph::addSample(const double* x, bool valid, bool index_invalid) {
  const auto id = static_cast<VertexId>(valid_.size());
  coords_.insert(coords_.end(), x, x + dimension_);
  valid_.push_back(valid ? 1 : 0);
  const bool indexed = valid || index_invalid;
  alive_.push_back(indexed ? 1 : 0);
  vertices_.emplace_back();
  if (valid) {
    vertices_.back().alive = true;
    valid_index_.add(id, x);
  } else if (index_invalid) {
    invalid_index_.add(id, x);
  }
  return id;
}

void SearchGraph::markStart(VertexId id) {
  starts_.push_back(id);
  Vertex& v = vertices_[id];
  v.start = true;
  v.cost_to_come = 0;
}

void SearchGraph::markGoal(VertexId id) {
  goals_.push_back(id);
  vertices_[id].goal = true;
}

void SearchGraph::initialiseBounds(VertexId id, double resolution_length) {
  Vertex& v = vertices_[id];
  v.lb_cost_to_come = kInfinity;
  for (VertexId s : starts_) v.lb_cost_to_come = std::min(v.lb_cost_to_come, distance(s, id));
  v.lb_cost_to_go = kInfinity;
  for (VertexId g : goals_) v.lb_cost_to_go = std::min(v.lb_cost_to_go, distance(id, g));
  v.lb_effort_to_come =
      std::isfinite(v.lb_cost_to_come)
          ? static_cast<std::uint64_t>(std::ceil(v.lb_cost_to_come / resolution_length))
          : 0;
}

bool SearchGraph::canBePruned(const double* x, double solution_cost) const {
  if (!std::isfinite(solution_cost)) return false;
  double to_come = kInfinity, to_go = kInfinity;
  for (VertexId s : starts_) to_come = std::min(to_come, distanceTo(s, x));
  for (VertexId g : goals_) to_go = std::min(to_go, distanceTo(g, x));
  return solution_cost < to_come + to_go;
}

SearchGraph::PruneResult SearchGraph::prune(double solution_cost) {
  PruneResult result;
  auto& pruned = result.samples;
  if (!std::isfinite(solution_cost)) return result;
  for (VertexId id = 0; id < valid_.size(); ++id) {
    if (!alive_[id] || vertices_[id].start || (!valid_[id] && !prune_invalid_)) continue;
    if (canBePruned(coordinates(id), solution_cost)) pruned.push_back(id);
  }
  for (VertexId id : pruned) {
    alive_[id] = 0;
    if (!valid_[id]) {
      invalid_index_.remove(id);
      continue;
    }
    valid_index_.remove(id);
    Vertex& v = vertices_[id];
    v.alive = false;
    if (v.forward_parent != kNoVertex) {
      auto& siblings = vertices_[v.forward_parent].forward_children;
      siblings.erase(std::remove(siblings.begin(), siblings.end(), id), siblings.end());
      result.edges.emplace_back(v.forward_parent, id);
      v.forward_parent = kNoVertex;
    }
    detachForwardSubtree(id, result);
    v.neighbours.clear();
    v.reverse_neighbours.clear();
    if (v.goal) goals_.erase(std::remove(goals_.begin(), goals_.end(), id), goals_.end());
  }
  if (!pruned.empty()) ++tag_;
  return result;
}

void SearchGraph::detachForwardSubtree(VertexId id, PruneResult& result) {
  // The vertex's descendants can no longer reach the start through it: they leave the tree
  // (as OMPL's EIT* lets them go) and may rejoin through other parents later.
  std::vector<VertexId> stack{id};
  while (!stack.empty()) {
    const VertexId v = stack.back();
    stack.pop_back();
    Vertex& vx = vertices_[v];
    for (VertexId c : vx.forward_children) {
      vertices_[c].forward_parent = kNoVertex;
      result.edges.emplace_back(v, c);
      stack.push_back(c);
    }
    vx.forward_children.clear();
    if (!vx.start) vx.cost_to_come = kInfinity;
  }
}

}  // namespace fdit::planners
