#include "fdit/nn/point_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fdit/common/infinity.h"
#include "fdit/nn/block_kernels.h"
#include "fdit/nn/result_sort.h"

namespace fdit::nn {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument("nn::PointIndex: " + message);
}

// The k best offers by (squared distance, id), kept as a max-heap in the caller's vector so
// that the worst member is at the front and is what bound() reports.
class KnnResult {
 public:
  // Points beyond `squared_bound` are never offered (kUnbounded: none until k are held).
  KnnResult(std::vector<Neighbour>& out, std::size_t k, Id exclude, double squared_bound)
      : heap_(out), k_(k), exclude_(exclude), bound_(squared_bound) {
    heap_.clear();
  }

  double bound() const { return bound_; }

  // Only called with squared_distance <= bound().
  void offer(double squared_distance, Id id) {
    if (id == exclude_) return;
    if (heap_.size() < k_) {
      heap_.push_back({id, squared_distance});
      std::push_heap(heap_.begin(), heap_.end(), precedes);
      if (heap_.size() == k_) updateBound();
      return;
    }
    if (squared_distance == bound_ && id > bound_id_) return;
    replaceWorst({id, squared_distance});
    updateBound();
  }

  void finish() { std::sort_heap(heap_.begin(), heap_.end(), precedes); }

 private:
  // The worst member leaves and `n` (which precedes it) enters: one sift down from the root,
  // where pop_heap then push_heap would walk the heap twice.
  void replaceWorst(Neighbour n) {
    const std::size_t size = heap_.size();
    std::size_t hole = 0;
    for (;;) {
      std::size_t child = 2 * hole + 1;
      if (child >= size) break;
      if (child + 1 < size && precedes(heap_[child], heap_[child + 1])) ++child;
      if (!precedes(n, heap_[child])) break;
      heap_[hole] = heap_[child];
      hole = child;
    }
    heap_[hole] = n;
  }

  void updateBound() {
    bound_ = heap_.front().squared_distance;
    bound_id_ = heap_.front().id;
  }

  std::vector<Neighbour>& heap_;
  std::size_t k_;
  Id exclude_;
  double bound_;  // until k are held: the caller's bound
  Id bound_id_ = kNoId;
};

class RadiusResult {
 public:
  RadiusResult(std::vector<Neighbour>& out, std::vector<Neighbour>& scratch, double squared_radius,
               Id exclude)
      : out_(out), scratch_(scratch), squared_radius_(squared_radius), exclude_(exclude) {
    out_.clear();
  }

  double bound() const { return squared_radius_; }
  void offer(double squared_distance, Id id) {
    if (id != exclude_) out_.push_back({id, squared_distance});
  }
  // A radius of the reverse search holds hundreds of points: bucket-sorted (result_sort.h).
  void finish() { sortResult(out_, scratch_); }

 private:
  std::vector<Neighbour>& out_;
  std::vector<Neighbour>& scratch_;
  double squared_radius_;
  Id exclude_;
};

// Runs a metric's kernel over blocks and offers each point within the result's bound. NaN
// distances (empty and removed lanes) fail the `<=` and are never offered.
template <Metric::Kind K, class Result>
class BlockScanner {
 public:
  BlockScanner(const PointBlocks& store, const QueryKernel<K>& kernel, Result& result)
      : store_(store), kernel_(kernel), result_(result) {}

  double bound() const { return result_.bound(); }

  void scanBlock(std::size_t b) {
    double d2[kBlockLanes];
    if constexpr (K == Metric::Kind::kPlanarArm) {
      kernel_.distances(store_.armBlock(b), d2);
    } else {
      kernel_.distances(store_.block(b), d2);
    }
    const Id* ids = store_.blockIds(b);
    for (std::size_t j = 0; j < kBlockLanes; ++j) {
      if (d2[j] <= result_.bound()) result_.offer(d2[j], ids[j]);
    }
  }

 private:
  const PointBlocks& store_;
  const QueryKernel<K>& kernel_;
  Result& result_;
};

// The same with the float pass first (PrefilterKernel): only lanes it keeps get their exact
// distance. The threshold follows the result's bound as it tightens.
template <Metric::Kind K, class Result>
class FilteredBlockScanner {
 public:
  FilteredBlockScanner(const PointBlocks& store, const PrefilterKernel<K>& filter,
                       const Metric& metric, const double* q, Result& result)
      : store_(store), filter_(filter), metric_(metric), q_(q), result_(result) {}

  double bound() const { return result_.bound(); }

  void scanBlock(std::size_t b) {
    if (result_.bound() != thresholded_bound_) {
      thresholded_bound_ = result_.bound();
      threshold_ = filter_.threshold(thresholded_bound_);
    }
    std::uint32_t mask = filter_.candidates(store_.floatBlock(b), threshold_);
    if (!mask) return;
    std::uint8_t lanes[kBlockLanes];
    std::size_t count = 0;
    while (mask) {
      lanes[count++] = static_cast<std::uint8_t>(__builtin_ctz(mask));
      mask &= mask - 1;
    }
    double d2[kBlockLanes];
    filter_.exactLanes(store_.block(b), lanes, count, d2);
    const Id* ids = store_.blockIds(b);
    for (std::size_t c = 0; c < count; ++c) {
      if (d2[c] <= result_.bound()) result_.offer(d2[c], ids[lanes[c]]);
    }
  }

 private:
  const PointBlocks& store_;
  const PrefilterKernel<K>& filter_;
  const Metric& metric_;
  const double* q_;
  Result& result_;
  double thresholded_bound_ = std::numeric_limits<double>::quiet_NaN();
  float threshold_ = 0;
};

// `descend`: through the tree, then the tail (points added since the tree was built); else
// every block in order.
template <class Scanner, class Kernel>
void scanAll(const PointBlocks& store, const KdTree& tree, const Kernel& kernel, Scanner& scanner,
             bool descend) {
  std::size_t b = 0;
  if (descend) {
    tree.search(kernel, scanner);
    b = store.orderedBlocks();
  }
  for (; b < store.usedBlocks(); ++b) scanner.scanBlock(b);
}

// `filtered`: run the float pass first where the metric has one. A search that starts from a
// finite bound asks for it, and an unbounded one that runs through every block in high
// dimensions (PointIndex::nearest, kUnboundedPrefilterMinDimension); elsewhere the first blocks
// are scanned unpruned anyway and a plain k-NN pays for the pass more than it saves
// (docs/design.md, reading 10).
template <Metric::Kind K, class Result>
void searchWith(const PointBlocks& store, const KdTree& tree, const Metric& metric, const double* q,
                Result& result, bool filtered, bool descend) {
  const QueryKernel<K> kernel(metric, q, store.dimension());
  if constexpr (K == Metric::Kind::kEuclidean || K == Metric::Kind::kAxisWeighted) {
    if (filtered && store.dimension() >= kPrefilterMinDimension &&
        store.largestMagnitude() < PointBlocks::kFloatCopyLimit) {
      const PrefilterKernel<K> filter(metric, q, store.dimension(), store.largestMagnitude());
      if (filter.usable()) {
        FilteredBlockScanner<K, Result> scanner(store, filter, metric, q, result);
        scanAll(store, tree, kernel, scanner, descend);
        return;
      }
    }
  }
  BlockScanner<K, Result> scanner(store, kernel, result);
  scanAll(store, tree, kernel, scanner, descend);
}

}  // namespace

const char* structureName(Structure structure) {
  switch (structure) {
    case Structure::kAuto:
      return "auto";
    case Structure::kKdTree:
      return "kd-tree";
    case Structure::kScan:
      return "scan";
    case Structure::kGnat:
      return "gnat";
  }
  return "?";
}

PointIndex::PointIndex(std::size_t dimension, Structure structure)
    : store_(dimension), structure_(structure) {
  if (dimension < 1 || dimension > kMaxDimension) {
    fail("dimension " + std::to_string(dimension) + " is outside [1, " +
         std::to_string(kMaxDimension) + "]");
  }
  if (structure_ == Structure::kAuto) {
    structure_ = Structure::kKdTree;
    tree_unbounded_ = dimension <= kKdTreeMaxDimension;
    tree_bounded_ = dimension < kTreeBoundedMinScanDimension;
  } else if (structure_ == Structure::kKdTree) {
    tree_unbounded_ = tree_bounded_ = true;
  }
  if (structure_ == Structure::kGnat) gnat_ = std::make_unique<GnatIndex>(dimension);
}

void PointIndex::add(Id id, const double* x) {
  add(&id, x, 1);
}

void PointIndex::add(const Id* ids, const double* x, std::size_t count) {
  const std::size_t n = dimension();
  for (std::size_t p = 0; p < count; ++p) {
    if (ids[p] == kNoId) fail("id " + std::to_string(kNoId) + " is reserved (kNoId)");
    if (store_.contains(ids[p])) fail("id " + std::to_string(ids[p]) + " is already present");
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[p * n + i])) {
        fail("point " + std::to_string(ids[p]) + " has a non-finite coordinate " +
             std::to_string(i));
      }
    }
  }
  for (std::size_t p = 0; p < count; ++p) {
    if (store_.contains(ids[p])) {  // repeated within this batch: undo the batch
      for (std::size_t undo = 0; undo < p; ++undo) store_.remove(ids[undo]);
      fail("id " + std::to_string(ids[p]) + " appears twice in one batch");
    }
    store_.append(ids[p], x + p * n);
    if (gnat_) gnat_->add(ids[p], x + p * n);
  }
}

void PointIndex::remove(Id id) {
  if (!store_.contains(id)) fail("remove: id " + std::to_string(id) + " is not present");
  store_.remove(id);
  if (gnat_) gnat_->remove(id);
}

void PointIndex::coordinates(Id id, double* out) const {
  if (!store_.contains(id)) fail("coordinates: id " + std::to_string(id) + " is not present");
  store_.coordinates(id, out);
}

void PointIndex::rebuild() {
  if (structure_ != Structure::kKdTree) return;
  store_.gatherLive(scratch_coords_, scratch_ids_);
  tree_.build(scratch_coords_.data(), scratch_ids_.size(), dimension(), scratch_order_);
  store_.assignOrdered(scratch_coords_, scratch_ids_, scratch_order_);
  tail_work_ = 0;
}

void PointIndex::rebuildIfDue() {
  if (structure_ != Structure::kKdTree) return;
  const double live = static_cast<double>(store_.size());
  const double rebuild_cost =
      kRebuildCostFactor * live * std::log2(2 + live / static_cast<double>(kBlockLanes));
  const std::size_t ordered_lanes = store_.orderedBlocks() * kBlockLanes;
  tail_work_ += static_cast<double>(store_.tailSize());
  if (tail_work_ > rebuild_cost || store_.deadLanes() > ordered_lanes / 8 + kBlockLanes) {
    rebuild();
  }
}

void PointIndex::checkQuery(const double* q, const Metric& metric) const {
  if (metric.dimension() != dimension()) {
    fail("a metric of dimension " + std::to_string(metric.dimension()) +
         " for points of dimension " + std::to_string(dimension()));
  }
  for (std::size_t i = 0; i < dimension(); ++i) {
    if (!std::isfinite(q[i])) fail("query coordinate " + std::to_string(i) + " is not finite");
  }
}

template <class Result>
void PointIndex::search(const double* q, const Metric& metric, Result& result,
                        bool filtered) const {
  switch (metric.kind()) {
    case Metric::Kind::kEuclidean:
      searchWith<Metric::Kind::kEuclidean>(store_, tree_, metric, q, result, filtered,
                                           descends(filtered));
      break;
    case Metric::Kind::kAxisWeighted:
      searchWith<Metric::Kind::kAxisWeighted>(store_, tree_, metric, q, result, filtered,
                                              descends(filtered));
      break;
    case Metric::Kind::kOriented:
      searchWith<Metric::Kind::kOriented>(store_, tree_, metric, q, result, filtered,
                                          descends(filtered));
      break;
    case Metric::Kind::kPlanarArm:
      searchWith<Metric::Kind::kPlanarArm>(store_, tree_, metric, q, result, filtered,
                                           descends(filtered));
      break;
  }
  result.finish();
}

void PointIndex::nearest(const double* q, std::size_t k, const Metric& metric,
                         std::vector<Neighbour>& out, Id exclude_id, double squared_bound) {
  checkQuery(q, metric);
  if (!(squared_bound >= 0))
    fail("squared bound " + std::to_string(squared_bound) + " is not >= 0");
  out.clear();
  if (k == 0) return;
  // GNAT prunes by Euclidean factors, which the arm's distance does not have: it is scanned.
  if (gnat_ && metric.kind() != Metric::Kind::kPlanarArm) {
    gnat_->nearest(q, k, metric, out, exclude_id);
    out.erase(std::find_if(out.begin(), out.end(),
                           [&](const Neighbour& m) { return m.squared_distance > squared_bound; }),
              out.end());
    return;
  }
  rebuildIfDue();
  if (metric.kind() == Metric::Kind::kPlanarArm) store_.keepArmJoints();
  KnnResult result(out, k, exclude_id, squared_bound);
  search(q, metric, result,
         squared_bound < kUnbounded ||
             (!tree_unbounded_ && dimension() >= kUnboundedPrefilterMinDimension));
}

void PointIndex::withinRadius(const double* q, double radius, const Metric& metric,
                              std::vector<Neighbour>& out, Id exclude_id) {
  checkQuery(q, metric);
  if (!(radius >= 0)) fail("radius " + std::to_string(radius) + " is not >= 0");
  if (gnat_ && metric.kind() != Metric::Kind::kPlanarArm) {
    return gnat_->withinRadius(q, radius, metric, out, exclude_id);
  }
  rebuildIfDue();
  if (metric.kind() == Metric::Kind::kPlanarArm) store_.keepArmJoints();
  RadiusResult result(out, scratch_neighbours_, radius * radius, exclude_id);
  // No float pass: a neighbourhood radius holds many points, which all need their exact
  // distance anyway.
  search(q, metric, result, false);
}

}  // namespace fdit::nn
