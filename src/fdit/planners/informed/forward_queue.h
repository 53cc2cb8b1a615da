#pragma once

#include <cstdint>
#include <functional>
#include <set>
#include <tuple>
#include <unordered_map>

#include "fdit/planners/informed/vertex.h"

namespace fdit::planners {

struct Edge {
  VertexId source = kNoVertex;
  VertexId target = kNoVertex;
};

// Keys of an edge in the forward queue: the admissible solution cost through it,
// g(s) + c^(s,t) + h~(t), and the estimated effort to the goal, e^(t) + checks left on (s,t).
struct ForwardKeys {
  double lower_bound = kInfinity;
  std::uint64_t effort = kInfiniteEffort;
};

// EIT*'s forward queue. Its front depends on the suboptimality factor eps: with eps = infinity
// it is the least-effort edge (ties: lower bound), with eps = 1 the lowest lower bound, and in
// between the least-effort edge among those whose lower bound is within eps of the best.
// Ties are broken by (source, target) so the order is deterministic.
class ForwardQueue {
 public:
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }

  void insertOrUpdate(const Edge& e, const ForwardKeys& k);
  // Updates the keys of (s, t) if it is queued; returns whether it was.
  bool updateIfQueued(const Edge& e, const ForwardKeys& k);
  void erase(const Edge& e);
  bool contains(const Edge& e) const { return keys_.count(code(e)) != 0; }

  Edge front(double suboptimality) const;
  Edge pop(double suboptimality);
  double minLowerBound() const;
  void clear();
  // Every queued edge, in (source, target) order.
  std::vector<Edge> edges() const;

 private:
  using ByCost = std::tuple<double, VertexId, VertexId>;
  using ByEffort = std::tuple<std::uint64_t, double, VertexId, VertexId>;
  static std::uint64_t code(const Edge& e) { return (std::uint64_t{e.source} << 32) | e.target; }

  std::unordered_map<std::uint64_t, ForwardKeys> keys_;
  std::set<ByCost> by_cost_;
  std::set<ByEffort> by_effort_;
};

}  // namespace fdit::planners
