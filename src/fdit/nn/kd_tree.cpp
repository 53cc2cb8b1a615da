#include "fdit/nn/kd_tree.h"

#include <algorithm>
#include <numeric>

namespace fdit::nn {

void KdTree::build(const double* coords, std::size_t count, std::size_t n,
                   std::vector<std::uint32_t>& order) {
  clear();
  n_ = n;
  order.resize(count);
  std::iota(order.begin(), order.end(), 0u);
  if (count == 0) return;
  coords_ = coords;
  order_ = order.data();
  const std::size_t leaves = (count + kBlockLanes - 1) / kBlockLanes;
  nodes_.reserve(2 * leaves);
  boxes_.reserve(2 * leaves * 2 * n);
  buildNode(0, count);
  coords_ = nullptr;
  order_ = nullptr;
}

std::uint32_t KdTree::buildNode(std::size_t begin, std::size_t end) {
  const auto node = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(Node{});
  boxes_.resize(boxes_.size() + 2 * n_);
  double* lo = boxes_.data() + node * 2 * n_;
  double* hi = lo + n_;
  const double* first = coords_ + static_cast<std::size_t>(order_[begin]) * n_;
  std::copy(first, first + n_, lo);
  std::copy(first, first + n_, hi);
  for (std::size_t p = begin + 1; p < end; ++p) {
    const double* x = coords_ + static_cast<std::size_t>(order_[p]) * n_;
    for (std::size_t i = 0; i < n_; ++i) {
      lo[i] = std::min(lo[i], x[i]);
      hi[i] = std::max(hi[i], x[i]);
    }
  }
  const std::size_t count = end - begin;
  if (count <= kBlockLanes) {
    nodes_[node].block = static_cast<std::uint32_t>(begin / kBlockLanes);
    return node;
  }
  std::size_t axis = 0;
  for (std::size_t i = 1; i < n_; ++i) {
    if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
  }
  const std::size_t blocks = (count + kBlockLanes - 1) / kBlockLanes;
  const std::size_t middle = begin + blocks / 2 * kBlockLanes;
  const double* c = coords_;
  const std::size_t n = n_;
  std::nth_element(
      order_ + begin, order_ + middle, order_ + end,
      [c, n, axis](std::uint32_t a, std::uint32_t b) { return c[a * n + axis] < c[b * n + axis]; });
  // `lo`, `hi` may move when the children grow boxes_; they are not used from here on.
  const std::uint32_t left = buildNode(begin, middle);
  const std::uint32_t right = buildNode(middle, end);
  nodes_[node].left = left;
  nodes_[node].right = right;
  return node;
}

}  // namespace fdit::nn
