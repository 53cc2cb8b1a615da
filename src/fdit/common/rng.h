#pragma once

#include <cstdint>

namespace fdit {

// A small, fully specified generator (SplitMix64 seeding xoshiro256**) with its own
// double conversion, so a scene generator's expansion is the same on every platform and
// standard library (std::uniform_real_distribution is not).
class StableRng {
 public:
  explicit StableRng(std::uint64_t seed);

  std::uint64_t next();
  // Uniform in [0, 1), 53 random bits.
  double uniform01();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

 private:
  std::uint64_t s_[4];
};

}  // namespace fdit
