#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "fdit/nn/metric.h"
#include "fdit/nn/neighbour.h"

namespace fdit::nn {

// OMPL's GNAT (what OMPL's own EIT* uses) behind PointIndex's interface, so the planner can run
// on it and a benchmark can compare cores that differ only in this structure. Results are
// exact and in PointIndex's (squared distance, id) order: a non-Euclidean query asks GNAT for
// the Euclidean k nearest, whose largest metric distance bounds the k-th one from above, then
// for every point within that bound's Euclidean radius, and filters them exactly.
class GnatIndex {
 public:
  explicit GnatIndex(std::size_t dimension);
  ~GnatIndex();
  GnatIndex(const GnatIndex&) = delete;
  GnatIndex& operator=(const GnatIndex&) = delete;

  std::size_t size() const;
  bool contains(Id id) const;
  void add(Id id, const double* x);
  void remove(Id id);
  void nearest(const double* q, std::size_t k, const Metric& metric, std::vector<Neighbour>& out,
               Id exclude_id = kNoId);
  void withinRadius(const double* q, double radius, const Metric& metric,
                    std::vector<Neighbour>& out, Id exclude_id = kNoId);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdit::nn
