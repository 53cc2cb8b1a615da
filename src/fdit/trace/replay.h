#pragma once

// The state of a run at one moment of its trace, rebuilt by applying events in order: what a
// renderer or the inspector draws for "after batch B", "at time t" or "at query N" without the
// planner. Applying an event that contradicts the state (an unknown sample, a tree edge to a
// pruned one) throws ReplayError, which is how `fdit trace validate` checks a trace's logic.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "fdit/trace/point_view.h"
#include "fdit/trace/records/events.h"
#include "fdit/trace/sample_slots.h"
#include "fdit/trace/trace_reader.h"

namespace fdit::trace {

class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Plain data, its point in ReplayState::point: copying a state (a checkpoint, a jump) then
// copies arrays, with no allocation per sample, and shares the points (ReplayState::points).
struct SampleState {
  SampleId id = kNoSample;
  std::size_t point_offset = 0;  // into the state's coordinates
  std::uint32_t point_size = 0;
  bool valid = true;
  bool alive = true;  // false once a batch pruned it
  std::uint32_t batch_added = 0;
  std::uint32_t batch_pruned = 0;  // meaningful when !alive
  // Forward tree. The root (the start) joins it when an add first names it as parent; a pruned
  // sample leaves it.
  bool in_tree = false;
  SampleId parent = kNoSample;  // kNoSample for the root and for samples outside the tree
  double edge_cost = 0;
  double cost_to_come = 0;
};

class ReplayState {
 public:
  // Rules (docs/trace-format.md, "Consistency"): added ids are new; pruned, tree, query and
  // path ids and charges name known samples; tree edges, query vertices and neighbours name
  // samples not pruned; an add is for a child outside the tree, a rewire or prune for one in it
  // (a rewire's old_parent being its current parent).
  void apply(const Record& record);
  // A query record read only as far as its key (replayUntil skips query bodies).
  void applySkippedQuery(const RecordKey& key);
  // Room for `samples` samples and `coordinates` coordinates, a hint from a caller that knows
  // how much a replay will add (ReplayCheckpoints: at most what its log holds), so the arrays
  // are not regrown and copied onto fresh pages as they fill.
  void reserve(std::size_t samples, std::size_t coordinates);

  // Every sample ever added, in the order added (deterministic for drawing).
  const std::vector<SampleState>& samples() const { return samples_; }
  const SampleState* sample(SampleId id) const;
  // Valid while points() lives (a state holds it).
  PointView point(const SampleState& s) const {
    return {coordinates_->data() + s.point_offset, s.point_size};
  }
  // The array every sample's point lies in (point_offset into it; null before the first
  // sample), for a caller that keeps the points without copying them (a frame): held by
  // someone else, it is never regrown or written below what its holders see.
  const std::shared_ptr<std::vector<double>>& points() const { return coordinates_; }
  bool inTree(SampleId id) const;
  // Tree edges (parent, child) in sample order.
  std::vector<std::pair<SampleId, SampleId>> treeEdges() const;
  // Edges the planner found in collision, in the order reported.
  const std::vector<std::pair<SampleId, SampleId>>& invalidEdges() const { return invalid_; }

  std::uint32_t batch() const { return batch_; }
  std::uint64_t iteration() const { return iteration_; }
  std::uint64_t records() const { return records_; }
  std::uint64_t queries() const { return queries_; }
  std::optional<std::uint64_t> lastQuery() const { return last_query_; }
  double wallTime() const { return wall_time_; }  // latest wall_time seen (batch, solution, end)
  const std::optional<SolutionEvent>& best() const { return best_; }
  const std::vector<SolutionEvent>& solutions() const { return solutions_; }
  const std::optional<EndEvent>& end() const { return end_; }
  std::size_t aliveCount() const { return alive_; }
  std::size_t treeSize() const { return tree_size_; }

 private:
  SampleState& known(SampleId id, const char* role);
  SampleState& alive(SampleId id, const char* role);
  void applyBatch(const BatchEvent& e);
  void applyQuery(const QueryEvent& e);
  void applyTree(const TreeEvent& e);
  void applySolution(const SolutionEvent& e);

  std::vector<SampleState> samples_;
  // Appends a sample's point to the shared array (below).
  std::size_t addPoint(const std::vector<double>& x);

  // Every sample's point, one after another: the first `coordinate_count_` of the array are
  // this state's. Copies of a state (checkpoints, the state a jump starts from) share the
  // array, so a copy costs the samples, not their points. A state adds a point in place when
  // it is the array's furthest (one past it has added) and the array need not regrow while
  // others hold it; when another state has added past it, it shares the points already there
  // if they are the same (a replay of the same log from a checkpoint always finds them so);
  // otherwise it copies its part to an array of its own.
  std::shared_ptr<std::vector<double>> coordinates_;
  std::size_t coordinate_count_ = 0;
  SampleSlots slots_;
  std::vector<std::pair<SampleId, SampleId>> invalid_;
  std::uint32_t batch_ = 0;
  std::uint64_t iteration_ = 0;
  std::uint64_t records_ = 0;
  std::uint64_t queries_ = 0;
  std::optional<std::uint64_t> last_query_;
  double wall_time_ = 0;
  std::optional<SolutionEvent> best_;
  std::vector<SolutionEvent> solutions_;
  std::optional<EndEvent> end_;
  std::size_t alive_ = 0;
  std::size_t tree_size_ = 0;
};

// Decodes the record `reader` has just advanced to into `out` and applies it to `state`: every
// check `fdit trace validate` makes, a ReplayError turned into the InputError every command
// reports for it ("record 7 at byte 1234 (a tree record): ..."). validate, info and the index
// that render and inspect use all read a trace through it, so they agree on what is valid.
void decodeChecked(TraceReader& reader, ReplayState& state, Record& out);

// Replays `reader` from where it stands until `stop(key)` is true for the next record (which
// is left unread for the caller) or the trace ends. Query records are skipped without decoding
// unless `decode_queries` (ReplayState needs only their numbers). Returns the records applied.
template <class Stop>
std::uint64_t replayUntil(TraceReader& reader, ReplayState& state, Stop stop,
                          bool decode_queries = false) {
  std::uint64_t applied = 0;
  RecordKey key;
  Record r;
  while (reader.advance(key)) {
    if (stop(key)) {
      reader.seek(reader.location());
      break;
    }
    if (key.type == EventType::kQuery && !decode_queries) {
      state.applySkippedQuery(key);
    } else {
      reader.decode(r);
      state.apply(r);
    }
    ++applied;
  }
  return applied;
}

}  // namespace fdit::trace
