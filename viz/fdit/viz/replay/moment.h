#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace fdit::viz {

// Which moment of a run a frame shows. A query moment is the state just before query N plus
// that query at one of its refinement steps; a batch moment the state once batch B's events are
// all applied; a time moment the state before the first batch, solution or end record whose
// wall_time is past t; the final moment the state at the trace's last whole record.
struct Moment {
  enum class Kind { kFinal, kBatch, kTime, kQuery };
  Kind kind = Kind::kFinal;
  std::uint32_t batch = 0;
  double time = 0;
  std::uint64_t query = 0;
  std::size_t step = 0;

  static Moment final() { return {}; }
  static Moment afterBatch(std::uint32_t b) { return {Kind::kBatch, b, 0, 0, 0}; }
  static Moment atTime(double t) { return {Kind::kTime, 0, t, 0, 0}; }
  static Moment atQuery(std::uint64_t q, std::size_t s) { return {Kind::kQuery, 0, 0, q, s}; }

  // "final", "batch 3", "t = 0.05 s", "query 120 step 2" (steps 0-based, as the trace's).
  std::string describe() const;
};

}  // namespace fdit::viz
