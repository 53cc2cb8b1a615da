#include "fdit/nn/result_sort.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <utility>

namespace fdit::nn {
namespace {

constexpr std::uint64_t kSignBit = std::uint64_t{1} << 63;
constexpr std::size_t kDigits = 8;  // bytes of a key, one pass each
constexpr std::size_t kBuckets = 256;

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

}  // namespace

void sortResult(std::vector<Neighbour>& results, std::vector<Neighbour>& scratch) {
  const std::size_t n = results.size();
  if (n < kRadixSortMinSize) {
    std::sort(results.begin(), results.end(), precedes);
    return;
  }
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

}  // namespace fdit::nn
