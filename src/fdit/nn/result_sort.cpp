#include "fdit/nn/result_sort.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

namespace fdit::nn {
namespace {

constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;
constexpr std::size_t kDigits = 8;  // bytes of a key, one pass each
constexpr std::size_t kBuckets = 256;
// At most this many distance buckets (on the stack).
constexpr std::size_t kMaxBuckets = 4096;

// An unsigned key that orders like the double: positive values with the sign bit set,
// negative ones with every bit flipped (a larger magnitude is smaller), and -0 as +0 so that
// the two stay equal, as `precedes` has them.
inline std::uint64_t orderKey(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  if (bits == kSignBit) return kSignBit;
  return (bits & kSignBit) ? ~bits : (bits | kSignBit);
}

inline bool idBefore(const Neighbour& a, const Neighbour& b) {
  return a.id < b.id;
}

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

// A stable LSD radix sort by the key, then each run of equal distances by id: for any input.
void radixSort(std::vector<Neighbour>& results, std::vector<Neighbour>& scratch) {
  const std::size_t n = results.size();
  // Every byte's histogram in one pass; a byte that all keys share (the exponent's, mostly:
  // a radius query's distances span a few binades) needs no pass of its own.
  std::uint32_t counts[kDigits][kBuckets] = {};
  for (const Neighbour& m : results) {
    const std::uint64_t key = orderKey(m.squared_distance);
    for (std::size_t d = 0; d < kDigits; ++d) ++counts[d][(key >> (8 * d)) & 0xff];
  }
  scratch.resize(n);
  Neighbour* from = results.data();
  Neighbour* to = scratch.data();
  for (std::size_t d = 0; d < kDigits; ++d) {
    std::uint32_t* count = counts[d];
    const std::uint64_t first_digit = (orderKey(from[0].squared_distance) >> (8 * d)) & 0xff;
    if (count[first_digit] == n) continue;
    // Counts become each bucket's first slot; stable: equal digits keep their order.
    std::uint32_t offset = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      const std::uint32_t c = count[b];
      count[b] = offset;
      offset += c;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t digit = (orderKey(from[i].squared_distance) >> (8 * d)) & 0xff;
      to[count[digit]++] = from[i];
    }
    std::swap(from, to);
  }
  if (from != results.data()) results.swap(scratch);
  // Equal distances are rare (lattice points, duplicates): sort each such run by id.
  Neighbour* m = results.data();
  for (std::size_t i = 0; i + 1 < n;) {
    std::size_t j = i + 1;
    while (j < n && m[j].squared_distance == m[i].squared_distance) ++j;
    if (j - i > 1) std::sort(m + i, m + j, idBefore);
    i = j;
  }
}

}  // namespace

void sortResult(std::vector<Neighbour>& results, std::vector<Neighbour>& scratch) {
  const std::size_t n = results.size();
  if (n < kRadixSortMinSize) {
    std::sort(results.begin(), results.end(), precedes);
    return;
  }
  // Buckets linear in the distance, about one a result, each then sorted by `precedes`: two
  // passes over the results and a few moves each, where the radix sort makes up to eight.
  // (d - lo) * scale never decreases as d grows, so every bucket's members precede the next
  // bucket's. A radius query's squared distances crowd towards the radius (their density
  // grows like d^(n/2 - 1)), which leaves the top buckets several members each, not hundreds.
  double lo = results[0].squared_distance, hi = lo;
  for (const Neighbour& m : results) {
    lo = std::min(lo, m.squared_distance);
    hi = std::max(hi, m.squared_distance);
  }
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) {  // all equal, or infinite: by the bits
    radixSort(results, scratch);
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
