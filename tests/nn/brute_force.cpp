#include "brute_force.h"

#include <algorithm>

namespace fdit::nn::testing {

std::vector<Neighbour> BruteForce::sortedAll(const double* q, const Metric& metric,
                                             Id exclude) const {
  std::vector<Neighbour> all;
  for (const auto& [id, x] : points_) {
    if (id != exclude) all.push_back({id, metric.squaredDistance(x.data(), q)});
  }
  std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) {
    if (a.squared_distance != b.squared_distance) return a.squared_distance < b.squared_distance;
    return a.id < b.id;
  });
  return all;
}

std::vector<Neighbour> BruteForce::nearest(const double* q, std::size_t k, const Metric& metric,
                                           Id exclude) const {
  std::vector<Neighbour> all = sortedAll(q, metric, exclude);
  if (all.size() > k) all.resize(k);
  return all;
}

std::vector<Neighbour> BruteForce::withinRadius(const double* q, double radius,
                                                const Metric& metric, Id exclude) const {
  std::vector<Neighbour> all = sortedAll(q, metric, exclude);
  const double r2 = radius * radius;
  all.erase(std::find_if(all.begin(), all.end(),
                         [r2](const Neighbour& n) { return !(n.squared_distance <= r2); }),
            all.end());
  return all;
}

}  // namespace fdit::nn::testing
