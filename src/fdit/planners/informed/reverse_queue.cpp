#include "fdit/planners/informed/reverse_queue.h"

#include <stdexcept>

namespace fdit::planners {

void ReverseQueue::insertOrUpdate(const Edge& e, const ReverseKeys& k) {
  const auto [it, inserted] = keys_.emplace(code(e), k);
  if (!inserted) {
    order_.erase(entry(e, it->second));
    it->second = k;
  }
  order_.insert(entry(e, k));
}

Edge ReverseQueue::front() const {
  if (order_.empty()) throw std::out_of_range("ReverseQueue::front on an empty queue");
  return {std::get<3>(*order_.begin()), std::get<4>(*order_.begin())};
}

Edge ReverseQueue::pop() {
  const Edge e = front();
  order_.erase(order_.begin());
  keys_.erase(code(e));
  return e;
}

double ReverseQueue::minSolutionCost() const {
  return order_.empty() ? kInfinity : std::get<0>(*order_.begin());
}

void ReverseQueue::clear() {
  keys_.clear();
  order_.clear();
}

}  // namespace fdit::planners
