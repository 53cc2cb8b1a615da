#include "fdit/nn/gnat_index.h"

#include <ompl/datastructures/NearestNeighborsGNAT.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace fdit::nn {

struct GnatIndex::Impl {
  explicit Impl(std::size_t n) : dimension(n), query(n) {
    gnat.setDistanceFunction([this](const Id& a, const Id& b) {
      const double* x = coords(a);
      const double* y = coords(b);
      double d2 = 0;
      for (std::size_t i = 0; i < dimension; ++i) d2 += (x[i] - y[i]) * (x[i] - y[i]);
      return std::sqrt(d2);
    });
  }
  // The query point travels through GNAT as the reserved id kNoId.
  const double* coords(Id id) const { return id == kNoId ? query.data() : &points.at(id)[0]; }

  // Candidates within Euclidean distance r, filtered to metric squared distance <= bound2.
  void collect(double r, double bound2, const Metric& metric, Id exclude,
               std::vector<Neighbour>& out) {
    candidates.clear();
    gnat.nearestR(kNoId, r, candidates);
    out.clear();
    for (Id id : candidates) {
      if (id == exclude) continue;
      const double d2 = metric.squaredDistance(query.data(), coords(id));
      if (d2 <= bound2) out.push_back({id, d2});
    }
    std::sort(out.begin(), out.end(), precedes);
  }

  std::size_t dimension;
  std::vector<double> query;
  std::unordered_map<Id, std::vector<double>> points;
  ompl::NearestNeighborsGNAT<Id> gnat;
  std::vector<Id> candidates;
};

GnatIndex::GnatIndex(std::size_t dimension) : impl_(std::make_unique<Impl>(dimension)) {}
GnatIndex::~GnatIndex() = default;

std::size_t GnatIndex::size() const {
  return impl_->points.size();
}
bool GnatIndex::contains(Id id) const {
  return impl_->points.count(id) != 0;
}

void GnatIndex::add(Id id, const double* x) {
  if (id == kNoId || contains(id)) throw std::invalid_argument("nn::GnatIndex: bad or repeated id");
  impl_->points.emplace(id, std::vector<double>(x, x + impl_->dimension));
  impl_->gnat.add(id);
}

void GnatIndex::remove(Id id) {
  if (!contains(id)) throw std::invalid_argument("nn::GnatIndex: no such id");
  impl_->gnat.remove(id);
  impl_->points.erase(id);
}

void GnatIndex::nearest(const double* q, std::size_t k, const Metric& metric,
                        std::vector<Neighbour>& out, Id exclude_id) {
  Impl& m = *impl_;
  out.clear();
  if (k == 0 || m.points.empty()) return;
  std::copy(q, q + m.dimension, m.query.begin());
  m.candidates.clear();
  m.gnat.nearestK(kNoId, k + 1, m.candidates);  // one more, in case the excluded id is among them
  m.candidates.erase(std::remove(m.candidates.begin(), m.candidates.end(), exclude_id),
                     m.candidates.end());
  if (m.candidates.size() > k) m.candidates.resize(k);
  if (m.candidates.size() < k) {  // fewer points than k: all of them
    withinRadius(q, std::numeric_limits<double>::infinity(), metric, out, exclude_id);
    return;
  }
  double bound2 = 0;
  for (Id id : m.candidates) bound2 = std::max(bound2, metric.squaredDistance(q, m.coords(id)));
  // c_lo * |x - y| <= d(x, y): every point within the metric bound lies within this radius
  // (widened a little for rounding).
  const double radius = std::sqrt(bound2) / metric.lowerFactor() * (1 + 1e-12) + 1e-300;
  m.collect(radius, bound2, metric, exclude_id, out);
  if (out.size() > k) out.resize(k);
}

void GnatIndex::withinRadius(const double* q, double radius, const Metric& metric,
                             std::vector<Neighbour>& out, Id exclude_id) {
  Impl& m = *impl_;
  std::copy(q, q + m.dimension, m.query.begin());
  const double euclidean = std::isinf(radius) ? std::numeric_limits<double>::max()
                                              : radius / metric.lowerFactor() * (1 + 1e-12);
  m.collect(euclidean, radius * radius, metric, exclude_id, out);
}

}  // namespace fdit::nn
