#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace fdit::nn {

// Points carry the caller's stable ids (the planner's sample ids). kNoId is never a point's
// id; as a query's `exclude_id` it excludes nothing.
using Id = std::uint32_t;
constexpr Id kNoId = std::numeric_limits<Id>::max();

// One query result. The squared distance is what is compared: two different squared
// distances can round to the same distance, so ordering by sqrt would not be a strict order.
struct Neighbour {
  Id id = kNoId;
  double squared_distance = 0;

  double distance() const { return std::sqrt(squared_distance); }
};

// The order of every result list: nearer first, ties broken by the smaller id, so results
// are deterministic and equal to a brute-force scan. A function object rather than a
// function, so that the heap and sort algorithms it is handed to inline it (as a function
// pointer it was not inlined, and took a fifth of a 2-D planner run).
struct Precedes {
  bool operator()(const Neighbour& a, const Neighbour& b) const {
    return a.squared_distance < b.squared_distance ||
           (a.squared_distance == b.squared_distance && a.id < b.id);
  }
};
inline constexpr Precedes precedes{};

// The first k of two result lists merged, in the same order: the k nearest of the union of
// two disjoint point sets (e.g. the valid and the invalid samples' indices, queried with the
// same metric and k). `out` must not be `a` or `b`.
inline void mergeNearest(const std::vector<Neighbour>& a, const std::vector<Neighbour>& b,
                         std::size_t k, std::vector<Neighbour>& out) {
  out.resize(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), out.begin(), precedes);
  if (out.size() > k) out.resize(k);
}

}  // namespace fdit::nn
