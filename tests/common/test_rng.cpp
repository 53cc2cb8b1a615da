#include <gtest/gtest.h>

#include "fdit/common/rng.h"

namespace fdit {
namespace {

// The generator is specified (SplitMix64 seeding xoshiro256**), so its stream is the same on
// every platform; these values were computed from the specification independently.
TEST(StableRng, FollowsTheSpecifiedStream) {
  StableRng rng(1);
  EXPECT_EQ(rng.next(), 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(rng.next(), 0x853b559647364ceaULL);
  EXPECT_EQ(rng.next(), 0x92f89756082a4514ULL);
}

TEST(StableRng, Uniform01UsesTheTop53Bits) {
  StableRng rng(1);
  EXPECT_DOUBLE_EQ(rng.uniform01(), 0.7029218331588505);
  EXPECT_DOUBLE_EQ(rng.uniform01(), 0.5204366199388569);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace fdit
