#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdit/nn/block_layout.h"

namespace fdit::nn {

// Internal to PointIndex: a k-d tree over the ordered blocks of a PointBlocks, one leaf per
// block. Every node keeps the bounding box of its points, and a search prunes a node when
// the query kernel's lower bound over that box exceeds the current bound. With a box (rather
// than the split planes alone) that bound is tight, and for the axis-weighted metric it is
// the metric's own distance to the box, so the search is exact with no bounding factor.
class KdTree {
 public:
  // Builds over `count` row-major points of dimension n and writes the leaf order: leaf b
  // holds order[b * kBlockLanes ...]. Splits hand the left child a whole number of blocks,
  // so only the last leaf is short and leaf b is exactly block b.
  void build(const double* coords, std::size_t count, std::size_t n,
             std::vector<std::uint32_t>& order);
  void clear() { nodes_.clear(), boxes_.clear(); }
  bool empty() const { return nodes_.empty(); }

  // Depth-first, nearer child first. Kernel: lowerBound(lo, hi). Collector: bound() (the
  // largest squared distance still of interest) and scanBlock(b).
  template <class Kernel, class Collector>
  void search(const Kernel& kernel, Collector& collector) const {
    if (!nodes_.empty()) visit(0, kernel, collector);
  }

 private:
  struct Node {
    std::uint32_t left = 0;  // 0: a leaf (the root is never a child)
    std::uint32_t right = 0;
    std::uint32_t block = 0;  // leaves only
  };

  std::uint32_t buildNode(std::size_t begin, std::size_t end);
  const double* lower(std::uint32_t node) const { return boxes_.data() + node * 2 * n_; }
  const double* upper(std::uint32_t node) const { return lower(node) + n_; }

  template <class Kernel, class Collector>
  void visit(std::uint32_t node, const Kernel& kernel, Collector& collector) const {
    const Node& nd = nodes_[node];
    if (nd.left == 0) {
      collector.scanBlock(nd.block);
      return;
    }
    const double bound_left = kernel.lowerBound(lower(nd.left), upper(nd.left));
    const double bound_right = kernel.lowerBound(lower(nd.right), upper(nd.right));
    // `<=`: a point at exactly the current bound can still enter with a smaller id.
    if (bound_left <= bound_right) {
      if (bound_left <= collector.bound()) visit(nd.left, kernel, collector);
      if (bound_right <= collector.bound()) visit(nd.right, kernel, collector);
    } else {
      if (bound_right <= collector.bound()) visit(nd.right, kernel, collector);
      if (bound_left <= collector.bound()) visit(nd.left, kernel, collector);
    }
  }

  std::size_t n_ = 0;
  std::vector<Node> nodes_;
  std::vector<double> boxes_;  // per node: lower corner, then upper corner
  // Used during build only.
  const double* coords_ = nullptr;
  std::uint32_t* order_ = nullptr;
};

}  // namespace fdit::nn
