// SampleSlots, the replay's id -> position table: the same answers whether the ids are the
// dense 0, 1, 2, ... a planner writes (a flat table) or scattered over the whole id range (a
// hash map from the first far id on), and a copy answers as the original.

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "fdit/trace/sample_slots.h"

namespace fdit::trace {
namespace {

void expectSameAs(const SampleSlots& slots, const std::map<SampleId, std::size_t>& truth,
                  std::mt19937& random) {
  for (const auto& [id, position] : truth) {
    ASSERT_EQ(slots.find(id), std::optional<std::size_t>(position)) << "id " << id;
  }
  std::uniform_int_distribution<SampleId> any;
  for (int k = 0; k < 1000; ++k) {
    const SampleId id = any(random);
    EXPECT_EQ(slots.find(id).has_value(), truth.count(id) == 1) << "id " << id;
  }
}

TEST(SampleSlots, DenseIdsAreFoundAndOthersAreNot) {
  SampleSlots slots;
  std::map<SampleId, std::size_t> truth;
  for (SampleId id = 0; id < 5000; id += 1 + id % 3) {
    const std::size_t position = truth.size();
    slots.insert(id, position);
    truth[id] = position;
  }
  std::mt19937 random(1);
  expectSameAs(slots, truth, random);
  EXPECT_FALSE(slots.find(5000).has_value());
  EXPECT_FALSE(slots.find(4294967295u).has_value());
}

TEST(SampleSlots, ScatteredIdsSwitchToAMapAndKeepEveryAnswer) {
  std::mt19937 random(2);
  std::uniform_int_distribution<SampleId> any;
  SampleSlots slots;
  std::map<SampleId, std::size_t> truth;
  for (SampleId id = 0; id < 300; ++id) {  // dense first, then far ids
    const std::size_t position = truth.size();
    slots.insert(id, position);
    truth[id] = position;
  }
  for (int k = 0; k < 2000; ++k) {
    const SampleId id = any(random);
    if (truth.count(id)) continue;
    const std::size_t position = truth.size();
    slots.insert(id, position);
    truth[id] = position;
  }
  expectSameAs(slots, truth, random);
  const SampleSlots copy = slots;
  expectSameAs(copy, truth, random);
}

}  // namespace
}  // namespace fdit::trace
