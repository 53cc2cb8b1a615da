#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "fdit/nn/gnat_index.h"
#include "fdit/nn/kd_tree.h"
#include "fdit/nn/metric.h"
#include "fdit/nn/neighbour.h"
#include "fdit/nn/point_blocks.h"

namespace fdit::nn {

// How a PointIndex answers queries. kKdTree: a k-d tree whose nodes prune every search;
// kScan: a linear scan of the blocks in the order the points came; kGnat: OMPL's GNAT (what
// OMPL's EIT* uses), kept for comparisons, not for speed. kAuto keeps the k-d tree in every
// dimension, because its leaf order puts nearby points into one block, and lets its nodes
// prune a search only where that pays (fdit_bench_knn, uniform points, N = 1e3 to 1e5): a
// plain search up to kKdTreeMaxDimension (in R^12 the tree is ~2.4x faster than the scan at
// N = 1e5 and level at 1e4; in R^14 level, in R^16 slower: it visits most leaves anyway), a
// bounded one (the float pass, below) below kTreeBoundedMinScanDimension; above, the search
// runs through every block in leaf order, where the float pass rules far blocks out sooner
// than the nodes' boxes do (R^8 and R^16: 1.1-1.4x faster than descending the tree, and
// faster than the same pass over blocks in arrival order).
enum class Structure : std::uint8_t { kAuto, kKdTree, kScan, kGnat };
constexpr std::size_t kKdTreeMaxDimension = 12;
constexpr std::size_t kTreeBoundedMinScanDimension = 8;
// Bounded Euclidean and axis-weighted queries run a float pass before the exact distances
// from this dimension on (block_kernels.h, PrefilterKernel); below it the pass saves nothing.
constexpr std::size_t kPrefilterMinDimension = 3;
// An unbounded k-NN runs the float pass too from this dimension on, where it goes through every
// block anyway: once it holds k points its bound is finite and the pass rules blocks out
// (`fdit plan --batches 30 --seed 1`, CPU a run, 9 interleaved pairs: eit 18-21 % less on DW-R16
// and RR-R16, fdit 5-8 %). Where the tree prunes a plain search (up to kKdTreeMaxDimension),
// scanning with the pass instead measured 4-13 % slower in R^8 and level in R^4.
constexpr std::size_t kUnboundedPrefilterMinDimension = kKdTreeMaxDimension + 1;

const char* structureName(Structure structure);

// A dynamic set of points in R^n with stable ids and EXACT nearest-neighbour queries under a
// per-query Metric. Results are sorted by (squared distance, id) and equal a brute-force scan
// with Metric::squaredDistance, distances included, bit for bit.
//
// Built for the planner's rhythm: add a batch, query many times, prune. Points added since
// the last (re)build sit in a tail that every query scans linearly; removed points leave dead
// lanes in the tree. A query first rebuilds the k-d tree when the tail scanning done since
// the last rebuild has cost about as much as a rebuild would (rent-or-buy: with the cost
// model right, at most about twice the work of the best schedule in hindsight; cheap when
// few queries follow a batch), or when more than an eighth of the tree's lanes are dead.
// Queries reuse the caller's `out` vector and allocate nothing once it has grown (a rebuild
// reuses its scratch). Queries are not const (they may rebuild) and not thread-safe: one
// index per thread.
class PointIndex {
 public:
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();

  // Throws std::invalid_argument for a dimension outside [1, kMaxDimension].
  explicit PointIndex(std::size_t dimension, Structure structure = Structure::kAuto);

  std::size_t dimension() const { return store_.dimension(); }
  std::size_t size() const { return store_.size(); }
  bool contains(Id id) const { return store_.contains(id); }
  // The structure in use: kAuto keeps a k-d tree (kKdTree), whose nodes it consults where
  // they pay (above).
  Structure structure() const { return structure_; }

  // Adds one point; `x` holds dimension() coordinates. Throws std::invalid_argument for
  // id == kNoId, an id already present or a non-finite coordinate (and adds nothing).
  void add(Id id, const double* x);
  // Adds `count` points, coordinates row-major. All or nothing, errors as above.
  void add(const Id* ids, const double* x, std::size_t count);
  // Throws std::invalid_argument when the id is not present.
  void remove(Id id);
  // Writes the point's dimension() coordinates; throws when the id is not present.
  void coordinates(Id id, double* out) const;
  void reserve(std::size_t points) { store_.reserve(points); }

  // The min(k, size) nearest points to q under `metric`, sorted by (squared distance, id);
  // `exclude_id` is left out (pass the query vertex's own id). Replaces `out`'s contents.
  // Only points with squared distance <= `squared_bound` are considered: a caller that knows
  // k points within some bound passes it, and the search prunes from the start instead of
  // from its k-th offer; the result is the same. With fewer within the bound, it holds those.
  void nearest(const double* q, std::size_t k, const Metric& metric, std::vector<Neighbour>& out,
               Id exclude_id = kNoId, double squared_bound = kUnbounded);
  // Every point with squared distance <= radius * radius, in the same order. radius >= 0;
  // infinity returns every point.
  void withinRadius(const double* q, double radius, const Metric& metric,
                    std::vector<Neighbour>& out, Id exclude_id = kNoId);

  // Builds the k-d tree now (no-op for kScan); queries do this themselves when due. Useful to
  // take the rebuild out of a timed section.
  void rebuild();

  // A rebuild of N points costs about this many times N * log2(N / kBlockLanes) point
  // distances of a scan (bench/knn_bench.cpp, N = 1e5: 7 in R^16, 9 in R^8, 13 in R^4).
  static constexpr double kRebuildCostFactor = 10;

 private:
  void rebuildIfDue();
  void checkQuery(const double* q, const Metric& metric) const;
  template <class Result>
  void search(const double* q, const Metric& metric, Result& result, bool filtered) const;
  // Whether a search descends the tree (else it runs through every block in order).
  bool descends(bool filtered) const { return filtered ? tree_bounded_ : tree_unbounded_; }

  PointBlocks store_;
  KdTree tree_;
  std::unique_ptr<GnatIndex> gnat_;  // answers the queries when structure_ is kGnat
  Structure structure_;
  bool tree_unbounded_ = false, tree_bounded_ = false;  // descends() for each kind of search
  double tail_work_ = 0;  // tail points scanned by queries since the last rebuild
  // Rebuild scratch, kept to reuse its capacity.
  std::vector<double> scratch_coords_;
  std::vector<Id> scratch_ids_;
  std::vector<std::uint32_t> scratch_order_;
  std::vector<Neighbour> scratch_neighbours_;  // the radius sort's working memory
};

}  // namespace fdit::nn
