#pragma once

#include <cstdint>
#include <set>
#include <tuple>
#include <unordered_map>

#include "fdit/planners/informed/forward_queue.h"

namespace fdit::planners {

// Keys of an edge (s, t) in the reverse search (s is in the reverse tree, t its candidate
// child): the admissible solution cost h~(s) + c^(t,s) + g_lb(t), the admissible cost-to-go
// of t through s, and the admissible solution effort. Ordered lexicographically, as EIT*'s
// cost-ordered reverse queue.
struct ReverseKeys {
  double solution_cost = kInfinity;
  double cost_to_go = kInfinity;
  std::uint64_t effort = kInfiniteEffort;
};

class ReverseQueue {
 public:
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }
  void insertOrUpdate(const Edge& e, const ReverseKeys& k);
  Edge pop();
  Edge front() const;
  double minSolutionCost() const;
  void clear();

 private:
  using Entry = std::tuple<double, double, std::uint64_t, VertexId, VertexId>;
  static std::uint64_t code(const Edge& e) { return (std::uint64_t{e.source} << 32) | e.target; }
  static Entry entry(const Edge& e, const ReverseKeys& k) {
    return {k.solution_cost, k.cost_to_go, k.effort, e.source, e.target};
  }

  std::unordered_map<std::uint64_t, ReverseKeys> keys_;
  std::set<Entry> order_;
};

}  // namespace fdit::planners
