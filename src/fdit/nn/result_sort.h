#pragma once

#include <cstddef>
#include <vector>

#include "fdit/nn/neighbour.h"

namespace fdit::nn {

// Below this many results sortResult() hands them to std::sort, which is faster there.
constexpr std::size_t kBucketSortMinSize = 96;

// Sorts `results` by (squared distance, id) -- the order of `precedes`, the same sequence
// std::sort with it gives -- for any non-NaN distances (-0 and +0 compare equal, as there).
// A radius query of the reverse search holds hundreds of points, where std::sort's
// mispredicted comparisons were a quarter of the reference planner's time. Large lists go
// into buckets linear in the distance, about one a result, each then sorted by `precedes`;
// lists of one distance or an infinite span (rare) go to std::sort. `scratch` is working
// memory, kept by the caller to reuse its capacity; the two vectors may trade buffers.
void sortResult(std::vector<Neighbour>& results, std::vector<Neighbour>& scratch);

}  // namespace fdit::nn
