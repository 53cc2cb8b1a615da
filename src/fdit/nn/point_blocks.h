#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fdit/nn/block_layout.h"
#include "fdit/nn/neighbour.h"

namespace fdit::nn {

// Internal to PointIndex: the points, in blocks of kBlockLanes (block_layout.h), and where
// each id lives. Blocks [0, orderedBlocks()) are in k-d tree leaf order and stay put until the
// next rebuild: a point removed from them leaves a poisoned lane (NaN coordinates, id kNoId),
// so the tree stays valid. Points added since go to the tail, blocks after the ordered ones,
// kept dense: a point removed from the tail is replaced by the tail's last point.
//
// Beside the doubles every lane has a float copy of its coordinates (the same layout): a
// bounded query runs a cheap float pass first and computes the exact distance only for the
// points the pass cannot rule out (block_kernels.h, PrefilterKernel).
//
// Ids index a lookup table, so memory grows with the largest id in use (4 bytes an id); the
// planner's ids count up from 0.
class PointBlocks {
 public:
  // Coordinates at least this large are not copied to floats (their copy holds 0).
  static constexpr double kFloatCopyLimit = 1e30;

  explicit PointBlocks(std::size_t dimension) : n_(dimension) {}

  std::size_t dimension() const { return n_; }
  std::size_t size() const { return live_; }
  bool contains(Id id) const { return id < lane_of_.size() && lane_of_[id] != kNoLane; }
  // Requires contains(id).
  void coordinates(Id id, double* out) const;

  // Requires !contains(id), id != kNoId and finite coordinates (PointIndex checks).
  void append(Id id, const double* x);
  // Requires contains(id).
  void remove(Id id);
  void reserve(std::size_t points);

  std::size_t orderedBlocks() const { return ordered_blocks_; }
  // Blocks holding any point: the ordered ones, then the tail's.
  std::size_t usedBlocks() const { return (end_lane_ + kBlockLanes - 1) / kBlockLanes; }
  std::size_t tailSize() const { return end_lane_ - ordered_blocks_ * kBlockLanes; }
  std::size_t deadLanes() const { return dead_; }
  const double* block(std::size_t b) const { return coords_.data() + b * n_ * kBlockLanes; }
  const float* floatBlock(std::size_t b) const {
    return float_coords_.data() + b * n_ * kBlockLanes;
  }
  // The largest |coordinate| of any point ever stored (bounds the float copy's rounding).
  double largestMagnitude() const { return largest_magnitude_; }

  // The planar arm's joints of every lane (planarArmJoints), kept from the first call of
  // keepArmJoints() on: block b holds, per axis i, 32 lanes of x then 32 of y at
  // armBlock(b) + 2 * i * kBlockLanes. The arm metric's distances then cost no cos or sin.
  void keepArmJoints();
  bool hasArmJoints() const { return arm_joints_kept_; }
  const double* armBlock(std::size_t b) const {
    return arm_joints_.data() + b * 2 * n_ * kBlockLanes;
  }
  const Id* blockIds(std::size_t b) const { return ids_.data() + b * kBlockLanes; }

  // Every live point, row-major, with its id: the input of a rebuild.
  void gatherLive(std::vector<double>& coords, std::vector<Id>& ids) const;
  // Replaces the contents with the given points in the given order, all of them ordered
  // (block b holds order[b * kBlockLanes ...]); `order` is a permutation of the indices.
  void assignOrdered(const std::vector<double>& coords, const std::vector<Id>& ids,
                     const std::vector<std::uint32_t>& order);

 private:
  static constexpr std::uint32_t kNoLane = 0xffffffffu;

  void growToLane(std::size_t lane);
  void writeLane(std::size_t lane, Id id, const double* x);
  void writeArmJoints(std::size_t lane, const double* x);
  void copyLane(std::size_t from, std::size_t to);
  void poisonLane(std::size_t lane);

  std::size_t n_;
  std::vector<double> coords_;       // n_ * kBlockLanes doubles a block
  std::vector<float> float_coords_;  // the same, rounded to float
  double largest_magnitude_ = 0;
  bool arm_joints_kept_ = false;
  std::vector<double> arm_joints_;  // 2 * n_ * kBlockLanes doubles a block, when kept

  std::vector<Id> ids_;  // per lane; kNoId in empty and removed lanes
  std::vector<std::uint32_t> lane_of_;
  std::size_t ordered_blocks_ = 0;
  std::size_t end_lane_ = 0;  // lanes [ordered end, end_lane_) are the tail's points
  std::size_t live_ = 0;
  std::size_t dead_ = 0;  // poisoned lanes among the ordered blocks
};

}  // namespace fdit::nn
