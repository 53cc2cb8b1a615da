#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "fdit/nn/point_index.h"
#include "fdit/planners/informed/edge_memory.h"
#include "fdit/planners/informed/vertex.h"

namespace fdit::planners {

// The implicit random geometric graph: every sample drawn (valid ones are vertices, invalid
// ones are kept only as FDIT*'s negative charges), their nearest-neighbour indices, what is
// known about edges, and the graph's version `tag` (bumped whenever samples come or go, which
// is what invalidates cached neighbour sets).
class SearchGraph {
 public:
  explicit SearchGraph(std::size_t dimension, nn::Structure structure = nn::Structure::kAuto);

  std::size_t dimension() const { return dimension_; }

  // Adds a sample and returns its id. Valid samples enter the vertex index, invalid ones the
  // charge index (when `index_invalid`; otherwise they are only counted).
  VertexId addSample(const double* x, bool valid, bool index_invalid);
  const double* coordinates(VertexId id) const { return &coords_[std::size_t{id} * dimension_]; }
  bool isValidSample(VertexId id) const { return valid_[id] != 0; }
  bool isAlive(VertexId id) const { return alive_[id] != 0; }
  Vertex& vertex(VertexId id) { return vertices_[id]; }
  const Vertex& vertex(VertexId id) const { return vertices_[id]; }
  std::size_t sampleCount() const { return valid_.size(); }

  void markStart(VertexId id);
  void markGoal(VertexId id);
  const std::vector<VertexId>& starts() const { return starts_; }
  const std::vector<VertexId>& goals() const { return goals_; }
  // Sets the straight-line bounds of a vertex from the current starts and goals.
  void initialiseBounds(VertexId id, double resolution_length);

  nn::PointIndex& validIndex() { return valid_index_; }
  nn::PointIndex& invalidIndex() { return invalid_index_; }
  std::size_t aliveValidCount() const { return valid_index_.size(); }

  // The charge pool of `charge_pool=all_drawn`: from now on, invalid samples are never pruned,
  // and valid samples handed to retainAsCharge() stay in drawnValidIndex() after pruning.
  void keepEveryDrawnSample() { prune_invalid_ = false; }
  void retainAsCharge(VertexId id) { drawn_valid_index_.add(id, coordinates(id)); }
  nn::PointIndex& drawnValidIndex() { return drawn_valid_index_; }

  EdgeMemory& edges() { return edges_; }
  const EdgeMemory& edges() const { return edges_; }

  std::uint64_t tag() const { return tag_; }
  void bumpTag() { ++tag_; }

  // True when no path through x can beat `solution_cost` (the informed-set rule).
  bool canBePruned(const double* x, double solution_cost) const;
  struct PruneResult {
    std::vector<VertexId> samples;                     // removed from the graph
    std::vector<std::pair<VertexId, VertexId>> edges;  // (parent, child) left the forward tree
  };
  // Removes every alive sample (valid and invalid, invalid ones not once every drawn sample is
  // kept; never a start) that can be pruned and detaches pruned vertices from the forward
  // tree; their subtrees leave the tree with them.
  PruneResult prune(double solution_cost);

  // Inline: the reverse search takes one for each of the hundreds of members of a radius
  // query, and a call each kept the independent sums from overlapping.
  double distance(VertexId a, VertexId b) const { return distanceTo(a, coordinates(b)); }
  double distanceTo(VertexId a, const double* x) const {
    const double* p = coordinates(a);
    double d2 = 0;
    for (std::size_t i = 0; i < dimension_; ++i) d2 += (p[i] - x[i]) * (p[i] - x[i]);
    return std::sqrt(d2);
  }

 private:
  void detachForwardSubtree(VertexId id, PruneResult& result);

  std::size_t dimension_;
  std::vector<double> coords_;
  std::vector<std::uint8_t> valid_;
  std::vector<std::uint8_t> alive_;
  std::vector<Vertex> vertices_;
  std::vector<VertexId> starts_, goals_;
  nn::PointIndex valid_index_;
  nn::PointIndex invalid_index_;
  nn::PointIndex drawn_valid_index_;
  bool prune_invalid_ = true;
  EdgeMemory edges_;
  std::uint64_t tag_ = 1;
};

}  // namespace fdit::planners
