#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "fdit/common/infinity.h"

namespace fdit::planners {

// Vertices are the planner's sample ids (trace::SampleId): dense, never reused.
using VertexId = std::uint32_t;
constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();
constexpr std::uint64_t kInfiniteEffort = std::numeric_limits<std::uint64_t>::max();

// Saturating sum of efforts: unknown (infinite) effort stays infinite.
inline std::uint64_t addEffort(std::uint64_t a, std::uint64_t b) {
  return a > kInfiniteEffort - b ? kInfiniteEffort : a + b;
}

// What the search knows of one valid sample. Invalid samples have no search data.
struct Vertex {
  bool alive = false;
  bool start = false;
  bool goal = false;

  // Admissible bounds from the straight lines to the start and the nearest goal.
  double lb_cost_to_come = kInfinity;
  double lb_cost_to_go = kInfinity;
  std::uint64_t lb_effort_to_come = 0;  // resolution segments on the straight line from the start

  // Forward tree (persists across batches; pruning detaches subtrees).
  VertexId forward_parent = kNoVertex;
  double forward_edge_cost = 0;
  double cost_to_come = kInfinity;
  std::vector<VertexId> forward_children;
  bool inForwardTree() const { return start || forward_parent != kNoVertex; }

  // Reverse search (rebuilt from the goals after every restart).
  VertexId reverse_parent = kNoVertex;
  std::vector<VertexId> reverse_children;
  double admissible_cost_to_go = kInfinity;
  double estimated_cost_to_go = kInfinity;
  std::uint64_t estimated_effort_to_go = kInfiniteEffort;
  std::uint64_t closed_tag = 0;  // the reverse search that expanded it (closed when current)
  bool inReverseTree() const { return goal || reverse_parent != kNoVertex; }

  // Sources of this vertex's incoming edges in the forward queue.
  std::vector<VertexId> forward_queue_sources;

  // Neighbours for the graph version `neighbours_tag` (the forward/shared set, and the reverse
  // search's own when it does not use the elliptical search).
  std::uint64_t neighbours_tag = 0;
  std::vector<VertexId> neighbours;
  std::uint64_t reverse_neighbours_tag = 0;
  std::vector<VertexId> reverse_neighbours;
};

}  // namespace fdit::planners
