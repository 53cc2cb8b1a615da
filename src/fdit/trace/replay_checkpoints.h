#pragma once

// The state of a run before any record of its trace, from the index alone: the replay log
// (every record that is not a query, trace_index.h) applied in order, the queries in between
// taken from the index's query table as a replay that skips query bodies takes them. The
// trace's queries are never decompressed, so reaching record 60,000 costs the log's records
// before it, not the 400 MB of queries.
//
// Checkpoints: from the second replay on (a viewer that jumps), a replay keeps (in memory) the
// state at batch starts a sixteenth of the log apart, and a caller done with the state of a
// moment it asked for hands it back (keepMoment), so a later moment replays from the nearest
// checkpoint before it: a few records for the next query or batch after one shown, at most a
// sixteenth of the log (plus a batch) for any other. A spaced checkpoint costs a copy of the
// state's samples and tree (the points are shared, ReplayState), which a one-shot render does
// not pay for: it asks once; a moment handed back costs none. A viewer also warms them between
// frames (warm()), so its first jump anywhere starts near one; and of the moments handed back,
// the newest kNear stay.

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "fdit/trace/replay.h"
#include "fdit/trace/trace_index.h"

namespace fdit::trace {

class ReplayCheckpoints {
 public:
  static constexpr std::size_t kSpread = 16;
  // Moments handed back (keepMoment): the newest this many stay.
  static constexpr std::size_t kNear = 8;

  // Whether a replay keeps checkpoints for the replays after it. A caller that asks for one
  // moment only (`fdit render` of one frame) says kNone: none is kept.
  enum class Keep { kCheckpoints, kNone };

  // `index` (with its replay log) must outlive this; `path` names the trace in messages.
  ReplayCheckpoints(const TraceIndex& index, std::string path, Keep keep = Keep::kCheckpoints);

  // What replaying the trace from its start up to record `seq` (not included) builds, for
  // 0 <= seq <= records(): the same state replayUntil makes. ReplayError when a record of the
  // log contradicts the state (it cannot for an index built from the trace).
  ReplayState before(std::uint64_t seq);
  // The same into `state`, reusing its memory: a viewer that jumps about copies a checkpoint
  // into arrays it already has instead of faulting in fresh pages for each.
  void before(std::uint64_t seq, ReplayState& state);
  // Takes back the state the last before() built, once its caller is done with it, as the
  // checkpoint at that record: the next query or batch after that moment replays from there,
  // and keeping it costs no copy. Ignored under Keep::kNone and for any other state.
  void keepMoment(ReplayState&& state);
  // The first record with a wall-clock time (batch, solution, end) after `time`, or records():
  // where "the run at time t" stops.
  std::uint64_t firstTimedAfter(double time) const;
  std::size_t checkpoints() const { return kept_.size(); }

  // Replays the log ahead of any request for about `budget`, keeping checkpoints a
  // kSpread-th of the log apart, so that a viewer's first jump anywhere already has one near:
  // a viewer calls it between frames. True while there is more to warm. Never throws: a log
  // that contradicts itself stops the warm-up, and the jump that reaches it reports it.
  bool warm(std::chrono::steady_clock::duration budget);
  bool warmed() const { return warming_.done; }

 private:
  struct Cursor {
    std::uint64_t seq = 0;
    std::size_t log_offset = 0;  // the next log record
    std::size_t query = 0;       // the next entry of the query table
  };
  struct Kept {
    Cursor at;
    ReplayState state;
    bool spaced = false;  // one of the kSpread-th apart ones, never let go
  };
  // Keeps a copy of the state at `at` (a batch start) unless one is kept there already.
  void keep(const Cursor& at, const ReplayState& state, bool spaced);
  void applyNext(Cursor& at, ReplayState& state, Record& scratch) const;

  const TraceIndex& index_;
  std::string path_;
  Keep keep_;
  std::map<std::uint64_t, Kept> kept_;  // by seq: the state before that record
  std::uint64_t calls_ = 0;             // before() calls so far
  // Seqs of the moments handed back, oldest first: one is let go once kNear newer ones are
  // kept, so a viewer scrubbing through every batch holds some kSpread + kNear states, not one
  // a batch.
  std::deque<std::uint64_t> near_;
  std::optional<Cursor> reached_;  // where the last before() stopped
  struct Warming {
    Cursor at;
    ReplayState state;
    std::size_t next_batch = 0;  // the first batch entry not passed yet
    std::size_t last_kept = 0;   // log offset of the last checkpoint it kept
    bool done = false;
  } warming_;
};

}  // namespace fdit::trace
