#pragma once

// A trace opened for drawing: its index, the scene rebuilt from the header, and SliceFrames at
// any moment of the run. The state at a moment comes from the index's replay log and the
// checkpoints kept at batch starts (trace/replay_checkpoints.h): no record of the trace is
// read for it, and only the query a moment shows is decoded, through the index.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/replay_checkpoints.h"
#include "fdit/trace/trace_index.h"
#include "fdit/viz/replay/moment.h"
#include "fdit/viz/slice/slice_frame.h"

namespace fdit::viz {

class TraceFrames {
 public:
  // Opens and indexes the trace and rebuilds its embedded scene. InputError when the file is
  // not a trace or its scene cannot be rebuilt; a truncated trace opens, with a warning.
  // `keep`: kNone for a caller that draws one moment (trace/replay_checkpoints.h).
  explicit TraceFrames(
      const std::string& path, trace::IndexCache cache = trace::IndexCache::kBesideTrace,
      trace::ReplayCheckpoints::Keep keep = trace::ReplayCheckpoints::Keep::kCheckpoints);

  const std::string& path() const { return path_; }
  const trace::Header& header() const { return trace_.header(); }
  const trace::TraceIndex& index() const { return trace_.index(); }
  trace::IndexedTrace& trace() { return trace_; }
  const scene::Scene& scene() const { return scene_; }
  // Things the reader should know (a truncated trace, samples or edges left out), each once.
  const std::vector<std::string>& warnings() const { return warnings_; }

  // The frame at `moment`. UsageError when the trace has no such moment (no query N, a step
  // past the query's, a batch after the last, a negative time), naming what it does have.
  SliceFrame frame(const Moment& moment);
  // Query N as recorded (UsageError when there is none).
  trace::QueryEvent query(std::uint64_t n);
  // Replays ahead for about `budget` so that later frames anywhere start near a kept state
  // (ReplayCheckpoints::warm); true while there is more to do.
  bool warm(std::chrono::steady_clock::duration budget) { return checkpoints_.warm(budget); }
  bool warmed() const { return checkpoints_.warmed(); }

 private:
  void warn(const std::string& message);
  // The replay's wall-clock time for a frame's caption; none for a run with a batch limit.
  std::optional<double> clock(const trace::ReplayState& state) const;
  SliceFrame frameAt(const Moment& moment, trace::ReplayState& state);
  // The frame's samples view the state's points (shared, not copied).
  SliceFrame frameOf(const trace::ReplayState& state);

  std::string path_;
  trace::IndexedTrace trace_;
  trace::ReplayCheckpoints checkpoints_;
  scene::Scene scene_;
  std::vector<std::string> warnings_;
};

}  // namespace fdit::viz
