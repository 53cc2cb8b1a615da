#include "fdit/nn/result_sort.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace fdit::nn {
namespace {

// At most this many distance buckets (on the stack).
constexpr std::size_t kMaxBuckets = 4096;

// Sorts a bucket's few members by insertion (std::sort for a crowded one).
void sortBucket(Neighbour* first, Neighbour* last) {
  if (last - first > 16) {
    std::sort(first, last, precedes);
    return;
  }
  for (Neighbour* i = first + 1; i < last; ++i) {
    const Neighbour m = *i;
    Neighbour* j = i;
    for (; j > first && precedes(m, j[-1]); --j) *j = j[-1];
    *j = m;
  }
}

}  // namespace

void sortResult(std::vector<Neighbour>& results, std::vector<Neighbour>& scratch) {
  const std::size_t n = results.size();
  if (n < kBucketSortMinSize) {
    std::sort(results.begin(), results.end(), precedes);
    return;
  }
  // Buckets linear in the distance, about one a result, each then sorted by `precedes`: two
  // passes over the results and a few moves each.
  // (d - lo) * scale never decreases as d grows, so every bucket's members precede the next
  // bucket's. A radius query's squared distances crowd towards the radius (their density
  // grows like d^(n/2 - 1)), which leaves the top buckets several members each, not hundreds.
  double lo = results[0].squared_distance, hi = lo;
  for (const Neighbour& m : results) {
    lo = std::min(lo, m.squared_distance);
    hi = std::max(hi, m.squared_distance);
  }
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) {  // all equal, or an infinite span: no buckets
    std::sort(results.begin(), results.end(), precedes);
    return;
  }
  const std::size_t buckets = std::min(n, kMaxBuckets);
  const double scale = static_cast<double>(buckets) / span;
  auto bucketOf = [&](double d) {
    const auto b = static_cast<std::size_t>((d - lo) * scale);
    return b < buckets ? b : buckets - 1;
  };
  std::uint32_t start[kMaxBuckets + 1];
  std::fill(start, start + buckets + 1, 0);
  for (const Neighbour& m : results) ++start[bucketOf(m.squared_distance) + 1];
  for (std::size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  scratch.resize(n);
  std::uint32_t fill[kMaxBuckets];
  std::copy(start, start + buckets, fill);
  for (const Neighbour& m : results) scratch[fill[bucketOf(m.squared_distance)]++] = m;
  results.swap(scratch);
  Neighbour* data = results.data();
  for (std::size_t b = 0; b < buckets; ++b) {
    if (start[b + 1] - start[b] > 1) sortBucket(data + start[b], data + start[b + 1]);
  }
}

}  // namespace fdit::nn
