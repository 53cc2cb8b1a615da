#pragma once

// The reference the fast index is held to: a literal scan of every point with
// Metric::squaredDistance, then a sort by (squared distance, id).

#include <cstddef>
#include <map>
#include <vector>

#include "fdit/nn/metric.h"
#include "fdit/nn/neighbour.h"

namespace fdit::nn::testing {

class BruteForce {
 public:
  void add(Id id, const std::vector<double>& x) { points_[id] = x; }
  void remove(Id id) { points_.erase(id); }
  std::size_t size() const { return points_.size(); }
  const std::map<Id, std::vector<double>>& points() const { return points_; }

  std::vector<Neighbour> nearest(const double* q, std::size_t k, const Metric& metric,
                                 Id exclude = kNoId) const;
  std::vector<Neighbour> withinRadius(const double* q, double radius, const Metric& metric,
                                      Id exclude = kNoId) const;

 private:
  std::vector<Neighbour> sortedAll(const double* q, const Metric& metric, Id exclude) const;

  std::map<Id, std::vector<double>> points_;
};

}  // namespace fdit::nn::testing
