#include "fdit/planners/informed/forward_queue.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdit::planners {

void ForwardQueue::insertOrUpdate(const Edge& e, const ForwardKeys& k) {
  if (updateIfQueued(e, k)) return;
  keys_.emplace(code(e), k);
  by_cost_.emplace(k.lower_bound, e.source, e.target);
  by_effort_.emplace(k.effort, k.lower_bound, e.source, e.target);
}

bool ForwardQueue::updateIfQueued(const Edge& e, const ForwardKeys& k) {
  const auto it = keys_.find(code(e));
  if (it == keys_.end()) return false;
  const ForwardKeys& old = it->second;
  if (old.lower_bound != k.lower_bound || old.effort != k.effort) {
    by_cost_.erase({old.lower_bound, e.source, e.target});
    by_effort_.erase({old.effort, old.lower_bound, e.source, e.target});
    by_cost_.emplace(k.lower_bound, e.source, e.target);
    by_effort_.emplace(k.effort, k.lower_bound, e.source, e.target);
    it->second = k;
  }
  return true;
}

void ForwardQueue::erase(const Edge& e) {
  const auto it = keys_.find(code(e));
  if (it == keys_.end()) return;
  by_cost_.erase({it->second.lower_bound, e.source, e.target});
  by_effort_.erase({it->second.effort, it->second.lower_bound, e.source, e.target});
  keys_.erase(it);
}

Edge ForwardQueue::front(double suboptimality) const {
  if (keys_.empty()) throw std::out_of_range("ForwardQueue::front on an empty queue");
  if (std::isinf(suboptimality)) {
    const auto& [effort, lb, s, t] = *by_effort_.begin();
    (void)effort;
    (void)lb;
    return {s, t};
  }
  const auto& [best_lb, bs, bt] = *by_cost_.begin();
  if (suboptimality <= 1.0 || !std::isfinite(best_lb)) return {bs, bt};
  // The least-effort edge among those within the inflated bound.
  const double bound = suboptimality * best_lb;
  Edge chosen{bs, bt};
  std::uint64_t chosen_effort = keys_.at(code(chosen)).effort;
  for (auto it = by_cost_.begin(); it != by_cost_.end() && std::get<0>(*it) < bound; ++it) {
    const Edge e{std::get<1>(*it), std::get<2>(*it)};
    const std::uint64_t effort = keys_.at(code(e)).effort;
    if (effort < chosen_effort) {
      chosen = e;
      chosen_effort = effort;
    }
  }
  return chosen;
}

Edge ForwardQueue::pop(double suboptimality) {
  const Edge e = front(suboptimality);
  erase(e);
  return e;
}

double ForwardQueue::minLowerBound() const {
  return by_cost_.empty() ? kInfinity : std::get<0>(*by_cost_.begin());
}

void ForwardQueue::clear() {
  keys_.clear();
  by_cost_.clear();
  by_effort_.clear();
}

std::vector<Edge> ForwardQueue::edges() const {
  std::vector<Edge> out;
  out.reserve(keys_.size());
  for (const auto& [c, k] : keys_)
    out.push_back({static_cast<VertexId>(c >> 32), static_cast<VertexId>(c)});
  std::sort(out.begin(), out.end(), [](const Edge& a, const Edge& b) {
    return std::tie(a.source, a.target) < std::tie(b.source, b.target);
  });
  return out;
}

}  // namespace fdit::planners
