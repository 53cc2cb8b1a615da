#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "fdit/common/rng.h"
#include "fdit/nn/result_sort.h"

namespace fdit::nn {
namespace {

// sortResult must give exactly std::sort's sequence with `precedes`: ids and distance bits.
void expectSortedLikeStdSort(std::vector<Neighbour> input) {
  std::vector<Neighbour> expected = input;
  std::sort(expected.begin(), expected.end(), precedes);
  std::vector<Neighbour> scratch;
  sortResult(input, scratch);
  ASSERT_EQ(input.size(), expected.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    ASSERT_EQ(input[i].id, expected[i].id) << "at " << i << " of " << input.size();
    // -0 and +0 are equal to `precedes`: the one kept in place may be either.
    ASSERT_EQ(input[i].squared_distance, expected[i].squared_distance) << "at " << i;
    if (expected[i].squared_distance != 0) {
      ASSERT_EQ(
          std::memcmp(&input[i].squared_distance, &expected[i].squared_distance, sizeof(double)), 0)
          << "at " << i;
    }
  }
}

// Distinct ids in a shuffled order, as a scan in tree-leaf order offers them.
std::vector<Neighbour> shuffledIds(StableRng& rng, std::size_t n) {
  std::vector<Neighbour> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i].id = static_cast<Id>(i * 7 + rng.next() % 7);
  for (std::size_t i = n; i > 1; --i) std::swap(v[i - 1], v[rng.next() % i]);
  return v;
}

TEST(ResultSort, MatchesStdSortOnRandomDistances) {
  StableRng rng(11);
  for (std::size_t n : {0, 1, 2, 5, 95, 96, 97, 300, 831, 2000, 10000}) {
    auto v = shuffledIds(rng, n);
    for (auto& m : v) m.squared_distance = rng.uniform(0, 3.5);
    expectSortedLikeStdSort(v);
  }
}

TEST(ResultSort, MatchesStdSortOnTieHeavyDistances) {
  StableRng rng(12);
  for (std::size_t n : {96, 200, 1000, 5000}) {
    for (std::size_t levels : {1, 2, 3, 17}) {
      auto v = shuffledIds(rng, n);
      for (auto& m : v) m.squared_distance = 0.25 * static_cast<double>(rng.next() % levels);
      expectSortedLikeStdSort(v);
    }
  }
}

TEST(ResultSort, MatchesStdSortAcrossBinadesZerosAndNegatives) {
  // Distances over many exponents (every key byte varies), zeros of both signs and negative
  // values (a rounding below zero must still sort first).
  StableRng rng(13);
  for (std::size_t n : {128, 1500}) {
    auto v = shuffledIds(rng, n);
    for (auto& m : v) {
      switch (rng.next() % 6) {
        case 0:
          m.squared_distance = 0.0;
          break;
        case 1:
          m.squared_distance = -0.0;
          break;
        case 2:
          m.squared_distance = -rng.uniform(0, 1e-12);
          break;
        case 3:
          m.squared_distance =
              std::numeric_limits<double>::denorm_min() * static_cast<double>(rng.next() % 5);
          break;
        case 4:
          m.squared_distance = std::numeric_limits<double>::infinity();
          break;
        default:
          m.squared_distance =
              std::ldexp(rng.uniform01(), static_cast<int>(rng.next() % 200) - 100);
      }
    }
    expectSortedLikeStdSort(v);
  }
}

TEST(ResultSort, ReusesScratchAcrossCalls) {
  StableRng rng(14);
  std::vector<Neighbour> scratch;
  for (int round = 0; round < 5; ++round) {
    auto v = shuffledIds(rng, 500 + 300 * static_cast<std::size_t>(round));
    for (auto& m : v) m.squared_distance = rng.uniform(0, 1);
    auto expected = v;
    std::sort(expected.begin(), expected.end(), precedes);
    sortResult(v, scratch);
    ASSERT_EQ(v.size(), expected.size());
    for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(v[i].id, expected[i].id);
  }
}

}  // namespace
}  // namespace fdit::nn
