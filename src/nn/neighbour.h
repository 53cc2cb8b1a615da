#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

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
// are deterministic and equal to a brute-force scan.
inline bool precedes(const Neighbour& a, const Neighbour& b) {
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.id < b.id);
}

}  // namespace fdit::nn
