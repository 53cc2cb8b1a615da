#pragma once

// A trace opened for drawing: its index, the scene rebuilt from the header, and SliceFrames at
// any moment of the run. Reaching a moment replays the records before it (query bodies are
// skipped, not decoded); the index lets a query be read without decoding its neighbours.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/trace_index.h"
#include "fdit/viz/replay/moment.h"
#include "fdit/viz/slice/slice_frame.h"

namespace fdit::trace {
class ReplayState;
}

namespace fdit::viz {

class TraceFrames {
 public:
  // Opens and indexes the trace and rebuilds its embedded scene. InputError when the file is
  // not a trace or its scene cannot be rebuilt; a truncated trace opens, with a warning.
  explicit TraceFrames(const std::string& path);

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

 private:
  void warn(const std::string& message);
  // The replay's wall-clock time for a frame's caption; none for a run with a batch limit.
  std::optional<double> clock(const trace::ReplayState& state) const;
  void rewind(trace::ReplayState& state);
  SliceFrame frameAt(const Moment& moment, trace::ReplayState& state);
  SliceFrame frameOf(const trace::ReplayState& state);

  std::string path_;
  trace::IndexedTrace trace_;
  scene::Scene scene_;
  std::vector<std::string> warnings_;
};

}  // namespace fdit::viz
