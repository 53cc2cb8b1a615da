#pragma once

// Moves through a trace's moments for the inspector: query to query, step to step (on into
// the next query), to the next query the FDIT* loop refined, to what a --pick rule finds, batch
// to batch. Moves change an InspectorState and stay inside the trace: at a bound a move does
// nothing and says so. Reading a query's summary decodes it once; the index answers the rest.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "fdit/viz/inspector/inspector_state.h"
#include "fdit/viz/replay/query_pick.h"

namespace fdit::viz {

class TraceFrames;

class TraceNavigator {
 public:
  // `frames` must outlive the navigator.
  explicit TraceNavigator(TraceFrames& frames);

  // Query numbers and batch numbers in file order.
  const std::vector<std::uint64_t>& queries() const { return queries_; }
  const std::vector<std::uint32_t>& batches() const { return batches_; }
  // Where query `n` is in queries(); nullopt when the trace has none such.
  std::optional<std::size_t> position(std::uint64_t n) const;

  struct QuerySummary {
    std::uint32_t batch = 0;
    std::size_t steps = 1;
    std::uint32_t chosen_step = 0;
    bool refined() const { return steps > 1; }
  };
  // UsageError when the trace has no query `n`.
  const QuerySummary& summary(std::uint64_t n);

  // Moves to a named moment; a query's step defaults to its chosen one. UsageError for a query
  // the trace does not have (a step or batch out of range shows when the frame is drawn).
  void toFinal(InspectorState& state) const;
  void toBatch(InspectorState& state, std::uint32_t batch) const;
  void toQuery(InspectorState& state, std::uint64_t n, std::optional<std::size_t> step = {});

  // Relative moves; each returns whether it moved. From a batch moment the next query is the
  // first after that batch, the previous one the last before its end; from the final moment
  // only backwards.
  bool nextQuery(InspectorState& state);
  bool previousQuery(InspectorState& state);
  bool firstQuery(InspectorState& state);
  bool lastQuery(InspectorState& state);
  // Steps of the shown query, on past its last (first) step to the next (previous) query.
  bool nextStep(InspectorState& state);
  bool previousStep(InspectorState& state);
  // The next (previous) query with more than one refinement step.
  bool nextRefinedQuery(InspectorState& state);
  bool previousRefinedQuery(InspectorState& state);
  bool nextBatch(InspectorState& state) const;
  bool previousBatch(InspectorState& state) const;
  // The query a --pick rule finds; false when none qualifies.
  bool pick(InspectorState& state, PickRule rule);

 private:
  // Positions in queries() of the first query after the moment and the last before it.
  std::optional<std::size_t> after(const Moment& m) const;
  std::optional<std::size_t> before(const Moment& m) const;
  std::uint64_t seqOf(std::size_t position) const;
  // Reads queries from `from` onward in one pass, noting each one's summary, until a refined
  // one; its position, or nullopt at the end.
  std::optional<std::size_t> scanForRefined(std::size_t from);

  TraceFrames& frames_;
  std::vector<std::uint64_t> queries_;
  std::vector<std::uint32_t> batches_;
  std::unordered_map<std::uint64_t, QuerySummary> summaries_;
};

// The inspector's keys: Left/Right step through the query's steps (and on), Up/Down move a
// query, Page Up/Down to the previous/next refined query, Home/End to the first/last query.
enum class InspectorKey { kLeft, kRight, kUp, kDown, kPageUp, kPageDown, kHome, kEnd };
// Returns whether the key moved the state.
bool pressKey(TraceNavigator& navigator, InspectorState& state, InspectorKey key);

}  // namespace fdit::viz
