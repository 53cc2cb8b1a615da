#pragma once

// One trace opened for inspecting: the frames and navigator over it, what the run's header and
// counters say, and the frame and figure for the state shown, kept until the state asks for
// another (stepping within a query reuses the replayed frame).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "fdit/viz/inspector/inspector_state.h"
#include "fdit/viz/inspector/trace_navigator.h"
#include "fdit/viz/render/render_request.h"
#include "fdit/viz/replay/trace_frames.h"
#include "fdit/viz/slice/slice_figure.h"

namespace fdit::viz {

// The run as a whole, from the index and the trace's last records.
struct RunSummary {
  std::string encoding;  // "JSON Lines" or "binary", "+ zstd" when compressed
  std::uint64_t file_bytes = 0;
  std::uint64_t records = 0, batches = 0, queries = 0, tree_events = 0, solutions = 0;
  std::optional<trace::SolutionEvent> first_solution, last_solution;
  std::optional<trace::EndEvent> end;  // nullopt in a truncated trace
};

class InspectorSession {
 public:
  // InputError when the file is not a trace or its scene cannot be rebuilt. `keep`: kNone for
  // a caller that shows one moment (a screenshot), which then pays for no checkpoints.
  explicit InspectorSession(
      const std::string& trace_path,
      trace::ReplayCheckpoints::Keep keep = trace::ReplayCheckpoints::Keep::kCheckpoints);
  ~InspectorSession();

  TraceFrames& frames() { return frames_; }
  TraceNavigator& navigator() { return navigator_; }
  const trace::Header& header() const { return frames_.header(); }
  const RunSummary& run() const { return run_; }

  // The frame the state shows. UsageError for a moment the trace does not have.
  const SliceFrame& frame(const InspectorState& state);
  // Takes `frame`, replayed elsewhere for moment `m` (initialState replays the moment the
  // command line asks for, to check it), as the frame of `m`: the first frame() for `m` then
  // replays nothing, where it would replay the same moment a second time. `replay_ms`: what
  // that replay took, for lastReplayMs().
  void show(const Moment& m, SliceFrame frame, double replay_ms);
  // Its figure on a page of `page` px.
  const SliceFigure& figure(const InspectorState& state, PageSize page);
  // How long the last frame() that replayed took, ms (what a step through the trace costs).
  double lastReplayMs() const { return replay_ms_; }
  // How many times frame() has replayed a moment so far.
  std::uint64_t replays() const { return frame_generation_; }

  // The `fdit render` request (and so the command line) that writes the figure the state
  // shows, at `page`, to `out`.
  RenderRequest renderRequest(const InspectorState& state, PageSize page,
                              const std::string& out) const;

 private:
  struct FigureKey {
    std::uint64_t frame = 0;  // frame_generation_ it was laid out for
    std::size_t step = 0;
    FigureOptions options;
    bool operator==(const FigureKey& o) const;
  };

  TraceFrames frames_;
  TraceNavigator navigator_;
  RunSummary run_;

  std::optional<Moment> frame_moment_;  // what frame_ was replayed for (its step aside)
  SliceFrame frame_;
  std::uint64_t frame_generation_ = 0;
  double replay_ms_ = 0;
  std::unique_ptr<SliceFigure> figure_;
  FigureKey figure_key_;
};

}  // namespace fdit::viz
