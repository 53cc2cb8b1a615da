#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdit/planners/informed/core_params.h"
#include "fdit/planners/informed/forward_queue.h"
#include "fdit/planners/informed/neighbour_finder.h"
#include "fdit/planners/informed/reverse_queue.h"
#include "fdit/planners/informed/search_context.h"
#include "fdit/planners/informed/search_graph.h"
#include "fdit/trace/records/observer.h"

namespace fdit::planners {

// Counters a run reports (OMPL progress properties and the trace's end record).
struct SearchCounters {
  std::uint64_t iterations = 0;
  std::uint32_t batches = 0;
  std::uint64_t samples = 0;          // drawn, valid and invalid (start and goals included)
  std::uint64_t invalid_samples = 0;  // drawn in collision
  std::uint64_t queries = 0;          // neighbour queries (once per vertex per batch)
  std::uint64_t state_checks = 0;     // single-state tests by the search (sparse checks, samples)
  std::uint64_t edge_checks = 0;      // full motion checks
  std::uint64_t reverse_restarts = 0;
};

// The EIT* search (Strub & Gammell, IJRR 2022) over an implicit RGG, with FDIT*'s neighbour
// search when configured: a reverse search from the goals with sparse collision checks
// computes admissible cost-to-go and effort-to-go heuristics; a forward search from the start,
// ordered by them (effort first until the first solution), checks edges fully and builds the
// tree. An edge of the reverse tree found invalid raises the sparse-check resolution and
// restarts the reverse search. When both searches are exhausted a new batch is sampled and
// states that cannot improve the solution are pruned. OMPL-free: see SearchContext.
class InformedSearch {
 public:
  InformedSearch(SearchContext& context, const CoreParams& core, const NeighbourParams& neighbours,
                 std::size_t dimension, std::vector<double> goal_for_pull);

  void setObserver(trace::PlannerObserver* observer) { observer_ = observer; }

  // Starts and goals, before the first run().
  void addStart(const double* x);
  void addGoal(const double* x);

  // Searches until the context says stop, the batch limit is reached, or no better solution
  // can exist. Returns why it stopped ("time limit", "batch limit", "optimal"). Can be called
  // again to continue.
  std::string run();

  double solutionCost() const { return solution_cost_; }
  const SearchCounters& counters() const;
  const SearchGraph& graph() const { return graph_; }

 private:
  bool closed(VertexId v) const { return graph_.vertex(v).closed_tag == reverse_tag_; }
  double suboptimality() const { return suboptimality_; }
  // Checks the edge s-t of this length still needs (its length: graph distance, passed in
  // because every caller has just computed it).
  std::uint64_t edgeEffort(VertexId s, VertexId t, double length) const;
  std::uint64_t segments(double length) const;

  void initialise();
  // k(q) and r(q) for the graph's current q, handed to the finder.
  void updateNeighbourhood(double measure);
  // charge_pool=all_drawn for the elliptical search: pruning spares the charges.
  bool keepsEveryDrawnSample() const;
  void iterate();
  void iterateForward();
  void iterateReverse();
  void improveApproximation();
  bool continueReverse();
  bool continueForward() const;

  // Targets of the outgoing edges of v: its neighbours and its tree parents and children.
  const std::vector<VertexId>& expand(VertexId v, bool reverse);
  const std::vector<VertexId>& neighbours(VertexId v, bool reverse);

  ForwardKeys forwardKeys(VertexId s, VertexId t) const;
  ReverseKeys reverseKeys(VertexId s, VertexId t) const;
  // reverseKeys() in two halves: the costs (and the edge's length), then the effort, which
  // needs the edge's memory; a candidate the solution cost rules out never pays that lookup.
  ReverseKeys reverseCosts(VertexId s, VertexId t, double& length) const;
  void addReverseEffort(VertexId s, VertexId t, double length, ReverseKeys& keys) const;
  void queueForward(VertexId s, VertexId t);
  Edge popForward();
  void clearForwardQueue();
  // open_targets_ recomputed from the queue, for the debug-build check that the counter, updated
  // at five places, stays right.
  std::uint64_t countOpenTargets() const;
  void rekeyForwardQueue();
  void expandIntoForwardQueue(VertexId v, VertexId except);
  void closeVertex(VertexId v);
  void restartReverse();

  bool isValid(VertexId s, VertexId t);
  bool couldBeValid(VertexId s, VertexId t);
  void registerInvalid(VertexId s, VertexId t);
  void updateSolution(VertexId goal);
  void setForwardParent(VertexId child, VertexId parent, double edge_cost);
  // Fills the reused tree record and hands it to the observer (which must be set).
  void emitTree(trace::TreeEvent::Kind kind, std::uint32_t batch, VertexId parent, VertexId child,
                VertexId old_parent, double edge_cost, double cost_to_come);

  SearchContext& ctx_;
  CoreParams core_;
  NeighbourParams nbr_;
  SearchGraph graph_;
  NeighbourFinder finder_;
  ForwardQueue forward_;
  ReverseQueue reverse_;
  trace::PlannerObserver* observer_ = nullptr;

  bool initialised_ = false;
  std::string stop_reason_;
  double solution_cost_ = kInfinity;
  double min_possible_cost_ = kInfinity;
  double suboptimality_;
  std::uint64_t reverse_tag_ = 1;
  std::uint64_t sparse_checks_ = 1;
  std::uint64_t open_targets_ = 0;  // forward-queue edges whose target is not closed
  std::vector<VertexId> reverse_touched_;
  std::vector<double> pending_coords_;
  std::vector<std::uint8_t> pending_valid_;
  std::uint32_t pending_valid_count_ = 0;
  SearchCounters counters_;

  // Scratch.
  std::vector<VertexId> expansion_;
  std::vector<double> probe_;
  trace::QueryEvent query_record_;
  trace::TreeEvent tree_record_;
};

}  // namespace fdit::planners
