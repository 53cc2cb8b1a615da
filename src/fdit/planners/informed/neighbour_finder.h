#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "fdit/force/coulomb.h"
#include "fdit/nn/metric.h"
#include "fdit/nn/neighbour.h"
#include "fdit/nn/point_index.h"
#include "fdit/planners/informed/core_params.h"
#include "fdit/planners/informed/search_graph.h"
#include "fdit/trace/records/events.h"

namespace fdit::planners {

// A batch's neighbourhood size: k(q) and r(q), and which of the two plain queries use.
struct Neighbourhood {
  std::size_t k = 1;
  double radius = 0;
  bool by_radius = false;  // plain queries take every valid sample within `radius`
};

// A vertex's neighbours for one batch: EIT*'s plain k-nearest (or r-nearest) valid samples,
// or FDIT*'s force-directed elliptical search (paper Alg. 1-4, docs/design.md, readings 1-6):
// the k nearest samples of either kind under an ellipsoidal metric are the charge set; while
// the invalid share Phi of that set is at least phi_max, their resultant Coulomb force
// reshapes the ellipsoid and the search runs again. The valid members of the kept set are the
// neighbours. The authors' variations (docs/design.md, "The authors' code") are parameters of
// the same stages. Fills a trace record of every step when asked.
class NeighbourFinder {
 public:
  NeighbourFinder(SearchGraph& graph, const NeighbourParams& params, std::vector<double> goal);

  void setNeighbourhood(const Neighbourhood& neighbourhood);
  // Shorthand: k = 0 means by radius (and then the elliptical search counts by radius too).
  void setNeighbourhood(std::size_t k, double radius) { setNeighbourhood({k, radius, k == 0}); }
  // As the trace's batch record has them: k(q) when it was computed (use_k_nearest=1 or
  // elliptical_k=always; else 0), the radius when plain queries use it (else 0).
  std::size_t k() const { return k_; }
  double radius() const { return by_radius_ ? radius_ : 0; }

  // Writes the neighbours of `v` to `out`: never v itself, never an edge known to be invalid,
  // never goal to goal. `record` (may be null) receives the query's steps; charges are listed
  // only when `with_charges`.
  void find(VertexId v, bool elliptical, std::vector<VertexId>& out, trace::QueryEvent* record,
            bool with_charges);

  // Returns a record's steps to the finder once the observer has seen them, so that the next
  // record reuses their memory.
  void reclaim(trace::QueryEvent& record);

  std::uint64_t refinementSteps() const { return refinement_steps_; }

  // Asked before every refinement step: true ends the loop there, keeping the last step. One
  // query of max_steps steps over a large graph can outlast the run's time limit by seconds;
  // the search checks its clock only between queries.
  void setStopCheck(std::function<bool()> should_stop) { should_stop_ = std::move(should_stop); }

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
  // What the refinement loop settled on: the step whose metric is kept, or (the authors' rule
  // when the first refinement raises Phi) the plain k-NN instead.
  struct Outcome {
    std::size_t chosen = 0;
    bool plain_fallback = false;
  };

  // Counts: k for the elliptical search (0: by radius), for plain k-NN queries (0: by radius).
  std::size_t ellipticalCount() const;
  std::size_t plainCount() const { return by_radius_ ? 0 : k_; }

  // The stages of find(): the first step (the ball, or the plain query), the refinement loop,
  // and the three ways to the result: the plain k-NN fallback, the authors' widened final
  // query, or the kept step's valid members.
  Step& firstStep(const double* x, VertexId v, bool elliptical, bool with_invalid);
  Outcome refine(const double* x, VertexId v, bool with_invalid, bool recording, bool with_charges);
  void plainFallback(const double* x, VertexId v, bool recording, std::vector<VertexId>& out);
  void widenedNeighbours(const double* x, VertexId v, std::size_t chosen, bool with_invalid,
                         bool recording, std::vector<VertexId>& out);
  // True when the widened query of k_wide samples holds every valid sample of the pool.
  bool widenedHoldsEveryValid(VertexId v, std::size_t k_wide, bool with_invalid);
  // Fills the next record slot from a step.
  void recordStep(const double* x, Step& step, bool with_charges);
  // Fills the next record slot with a step's counts only (the widened and fallback queries).
  void recordCounts(const Step& step, const std::vector<double>& direction,
                    const trace::Ellipsoid& ellipsoid);

  // A charge set: the `count` nearest under `metric` from the charge pool (count 0: every
  // sample within the radius), invalid samples too when `with_invalid`, by charge_count.
  // `squared_bound`: k samples of the pool are known within it (it only makes the search
  // cheaper; the set is the same).
  void gatherCharges(const double* x, VertexId exclude, const nn::Metric& metric, bool with_invalid,
                     std::size_t count, std::vector<nn::Neighbour>& out,
                     double squared_bound = nn::PointIndex::kUnbounded);
  // The step after the earliest of steps 0..index-1 whose members equal `current`'s, or null.
  const Step* followerOfSame(const Step& current, std::size_t index) const;
  // An upper bound on the k-th squared distance under `metric`, from the samples of steps
  // 0..steps-1 (the last of them a whole set of k).
  double squaredBoundFrom(const double* x, std::size_t steps, const nn::Metric& metric);
  // The plain Euclidean query of the graph's valid samples: `count` nearest (k_includes_self
  // counts x among them) or, count 0, every one within the radius.
  void plainQuery(const double* x, VertexId exclude, std::size_t count,
                  std::vector<nn::Neighbour>& out);
  nn::PointIndex& validPool();
  void score(Step& step) const;
  static bool sameMembers(const Step& a, const Step& b);
  // Computes the step's resultant force on x (once), and, when asked, fills contributions_
  // (each member's share, row by row) for it.
  void resultant(const double* x, Step& step, bool with_contributions);
  // Starts a query at x: no charge has a slot yet.
  void beginQuery(const double* x);
  // |p - x|, summed axis by axis as the charge terms need it (the record's distance is the
  // same value with or without a term); writes p - x to `offset` when it is not null.
  double offsetLength(const double* p, const double* x, double* offset) const;
  // A sample's slot in this query's charge terms, computed on its first use in the query.
  std::uint32_t chargeSlot(const double* x, VertexId id);
  // A sample's planar-arm joints (x then y), walked out once a run (metric=planar_arm).
  const double* armJoints(VertexId id);
  nn::Metric shape(const std::vector<double>& direction, double coherence, trace::Ellipsoid* out);
  void record(const double* x, Step& step, const std::vector<double>& direction,
              const trace::Ellipsoid& ellipsoid, bool with_charges, trace::RefinementStep& out);
  void keepValid(VertexId v, const std::vector<nn::Neighbour>& members, std::vector<VertexId>& out);
  void ballEllipsoid(bool elliptical);

  SearchGraph& graph_;
  NeighbourParams params_;
  std::vector<double> goal_;
  std::size_t n_;
  double falloff_;
  nn::Metric base_;  // the ball's metric and the falloff's distance (`metric`)
  std::size_t k_ = 1;
  double radius_ = 0;
  bool by_radius_ = false;
  std::uint64_t refinement_steps_ = 0;
  std::function<bool()> should_stop_;
  bool uses_forces_;  // the search itself computes forces (neighbours=elliptical, force=1)

  // Scratch, reused across queries.
  std::vector<Step> steps_;
  std::vector<nn::Neighbour> from_valid_, from_invalid_, plain_neighbours_;
  std::vector<double> contributions_, bound_distances_, ones_, v_, weights_, direction_,
      shape_direction_;
  // This query's charges, each computed once (chargeSlot): offsets row by row, terms, power
  // memos; a sample's slot is valid while its stamp is the query's.
  std::uint32_t query_stamp_ = 0, charge_slots_ = 0;
  std::vector<std::uint32_t> charge_stamp_, charge_slot_of_, member_slots_;
  std::vector<double> charge_offsets_, charge_memos_, query_joints_;
  std::vector<force::ChargeTerm> charge_terms_, terms_;
  std::vector<double> sample_joints_;
  std::vector<std::uint8_t> joints_known_;
  std::vector<std::uint32_t> seen_stamp_;  // per sample: == stamp_ when already counted
  std::uint32_t stamp_ = 0;
  trace::Ellipsoid ellipsoid_;
  std::vector<trace::RefinementStep> record_pool_;
  std::size_t recorded_ = 0;  // record slots filled by the current query
  std::vector<VertexId> plain_ids_;
};

}  // namespace fdit::planners
