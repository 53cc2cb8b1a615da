#pragma once

#include <cstdint>
#include <vector>

#include "fdit/nn/metric.h"
#include "fdit/nn/neighbour.h"
#include "fdit/planners/informed/core_params.h"
#include "fdit/planners/informed/search_graph.h"
#include "fdit/trace/events.h"

namespace fdit::planners {

// A vertex's neighbours for one batch: EIT*'s plain k-nearest (or r-nearest) valid samples,
// or FDIT*'s force-directed elliptical search (paper Alg. 1-4, docs/design.md, readings 1-6): the k
// nearest samples of either kind under an ellipsoidal metric are the charge set; while the
// invalid share Phi of that set is at least phi_max, their resultant Coulomb force reshapes
// the ellipsoid and the search runs again. The valid members of the kept set are the
// neighbours. Fills a trace record of every step when asked.
class NeighbourFinder {
 public:
  NeighbourFinder(SearchGraph& graph, const NeighbourParams& params, std::vector<double> goal);

  // The batch's neighbourhood size: k (k-nearest) or radius (r-nearest, k = 0).
  void setNeighbourhood(std::size_t k, double radius);
  std::size_t k() const { return k_; }
  double radius() const { return radius_; }

  // Writes the neighbours of `v` to `out`: never v itself, never an edge known to be invalid,
  // never goal to goal. `record` (may be null) receives the query's steps; charges are listed
  // only when `with_charges`.
  void find(VertexId v, bool elliptical, std::vector<VertexId>& out, trace::QueryEvent* record,
            bool with_charges);

  // Returns a record's steps to the finder once the observer has seen them, so that the next
  // record reuses their memory.
  void reclaim(trace::QueryEvent& record);

  std::uint64_t refinementSteps() const { return refinement_steps_; }

 private:
  struct Step {
    nn::Metric metric;
    std::vector<nn::Neighbour> members;  // sorted by (metric distance, id)
    std::uint32_t negatives = 0, positives = 0;
    double phi = 0;
    // The members' resultant force, once computed (`has_force`), and its coherence.
    bool has_force = false;
    std::vector<double> force;
    double coherence = 0;
  };

  // The stages of find(): the ball, the refinement loop (returns the kept step), and the
  // authors' widened final query.
  Step& ball(const double* x, VertexId v, bool with_invalid);
  std::size_t refine(const double* x, VertexId v, bool with_invalid, bool recording,
                     bool with_charges);
  void widenedNeighbours(const double* x, VertexId v, std::size_t chosen, bool with_invalid,
                         bool recording, std::vector<VertexId>& out);
  // Fills the next record slot from a step.
  void recordStep(const double* x, Step& step, bool with_charges);

  void gather(const double* x, VertexId exclude, const nn::Metric& metric, bool with_invalid,
              std::size_t k, std::vector<nn::Neighbour>& out);
  void score(Step& step) const;
  static bool sameMembers(const Step& a, const Step& b);
  // Computes the step's resultant force on x (once) and fills contributions_ for it.
  void resultant(const double* x, Step& step);
  nn::Metric shape(const std::vector<double>& direction, double coherence, trace::Ellipsoid* out);
  void record(const double* x, Step& step, const std::vector<double>& direction,
              const trace::Ellipsoid& ellipsoid, bool with_charges, trace::RefinementStep& out);
  void keepValid(VertexId v, const std::vector<nn::Neighbour>& members, std::vector<VertexId>& out);

  SearchGraph& graph_;
  NeighbourParams params_;
  std::vector<double> goal_;
  std::size_t n_;
  double falloff_;
  std::size_t k_ = 1;
  double radius_ = 0;
  std::uint64_t refinement_steps_ = 0;

  // Scratch, reused across queries.
  std::vector<Step> steps_;
  std::vector<nn::Neighbour> from_valid_, from_invalid_, plain_neighbours_;
  std::vector<double> positions_, contributions_, ones_, v_, direction_, shape_direction_;
  std::vector<std::int8_t> signs_;
  trace::Ellipsoid ellipsoid_;
  std::vector<trace::RefinementStep> record_pool_;
  std::size_t recorded_ = 0;  // record slots filled by the current query
  std::vector<VertexId> plain_ids_;
};

}  // namespace fdit::planners
