#pragma once

// A made-up but self-consistent run, for tests and benchmarks of everything that reads traces
// before (or without) a planner: batches of samples with pruning, elliptical queries with
// refinement steps and charge sets, tree adds, rewires and prunes, invalid edges, solutions and
// an end record. Every id it names exists and is alive, so ReplayState accepts it; the same
// spec always gives the same events.

#include <cstdint>

#include "fdit/trace/records/events.h"
#include "fdit/trace/records/observer.h"

namespace fdit::trace {

struct SyntheticRunSpec {
  std::uint32_t dimension = 2;
  std::uint32_t batches = 4;
  std::uint32_t samples_per_batch = 200;
  std::uint32_t queries_per_batch = 100;
  std::uint32_t steps = 8;     // refinement steps per query
  std::uint32_t charges = 20;  // charges per step (k)
  double invalid_fraction = 0.3;
  std::uint64_t seed = 1;
};

// A header for the spec's unit box (no scene file behind it).
Header syntheticHeader(const SyntheticRunSpec& spec);
// Calls the observer as a planner would; honours wantsCharges().
void emitSyntheticRun(const SyntheticRunSpec& spec, PlannerObserver& observer);

}  // namespace fdit::trace
