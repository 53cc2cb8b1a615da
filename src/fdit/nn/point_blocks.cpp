#include "fdit/nn/point_blocks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdit/nn/metric.h"

namespace fdit::nn {
namespace {
const double kPoison = std::numeric_limits<double>::quiet_NaN();
const float kFloatPoison = std::numeric_limits<float>::quiet_NaN();
}  // namespace

void PointBlocks::coordinates(Id id, double* out) const {
  const std::size_t lane = lane_of_[id];
  for (std::size_t i = 0; i < n_; ++i) out[i] = coords_[coordinateOffset(lane, i, n_)];
}

void PointBlocks::reserve(std::size_t points) {
  const std::size_t blocks = (points + kBlockLanes - 1) / kBlockLanes + 1;
  coords_.reserve(blocks * n_ * kBlockLanes);
  float_coords_.reserve(blocks * n_ * kBlockLanes);
  ids_.reserve(blocks * kBlockLanes);
}

void PointBlocks::growToLane(std::size_t lane) {
  while (ids_.size() <= lane) {
    coords_.resize(coords_.size() + n_ * kBlockLanes, kPoison);
    float_coords_.resize(float_coords_.size() + n_ * kBlockLanes, kFloatPoison);
    if (arm_joints_kept_) arm_joints_.resize(arm_joints_.size() + 2 * n_ * kBlockLanes, kPoison);
    ids_.resize(ids_.size() + kBlockLanes, kNoId);
  }
}

void PointBlocks::writeLane(std::size_t lane, Id id, const double* x) {
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t at = coordinateOffset(lane, i, n_);
    coords_[at] = x[i];
    // Beyond float's range the copy is meaningless; the index then never runs the float pass
    // (PointIndex checks largestMagnitude()).
    float_coords_[at] = std::abs(x[i]) < kFloatCopyLimit ? static_cast<float>(x[i]) : 0.0f;
    largest_magnitude_ = std::max(largest_magnitude_, std::abs(x[i]));
  }
  if (arm_joints_kept_) writeArmJoints(lane, x);
  ids_[lane] = id;
  if (id >= lane_of_.size()) lane_of_.resize(static_cast<std::size_t>(id) + 1, kNoLane);
  lane_of_[id] = static_cast<std::uint32_t>(lane);
}

void PointBlocks::writeArmJoints(std::size_t lane, const double* x) {
  double jx[kMaxDimension], jy[kMaxDimension];
  planarArmJoints(x, n_, jx, jy);
  double* block = arm_joints_.data() + blockOfLane(lane) * 2 * n_ * kBlockLanes;
  for (std::size_t i = 0; i < n_; ++i) {
    block[2 * i * kBlockLanes + laneInBlock(lane)] = jx[i];
    block[(2 * i + 1) * kBlockLanes + laneInBlock(lane)] = jy[i];
  }
}

void PointBlocks::keepArmJoints() {
  if (arm_joints_kept_) return;
  arm_joints_kept_ = true;
  arm_joints_.assign(coords_.size() * 2, kPoison);
  double x[kMaxDimension];
  for (std::size_t lane = 0; lane < end_lane_; ++lane) {
    if (ids_[lane] == kNoId) continue;
    for (std::size_t i = 0; i < n_; ++i) x[i] = coords_[coordinateOffset(lane, i, n_)];
    writeArmJoints(lane, x);
  }
}

void PointBlocks::copyLane(std::size_t from, std::size_t to) {
  for (std::size_t i = 0; i < n_; ++i) {
    coords_[coordinateOffset(to, i, n_)] = coords_[coordinateOffset(from, i, n_)];
    float_coords_[coordinateOffset(to, i, n_)] = float_coords_[coordinateOffset(from, i, n_)];
  }
  if (arm_joints_kept_) {
    const double* a = arm_joints_.data() + blockOfLane(from) * 2 * n_ * kBlockLanes;
    double* b = arm_joints_.data() + blockOfLane(to) * 2 * n_ * kBlockLanes;
    for (std::size_t r = 0; r < 2 * n_; ++r) {
      b[r * kBlockLanes + laneInBlock(to)] = a[r * kBlockLanes + laneInBlock(from)];
    }
  }
}

void PointBlocks::poisonLane(std::size_t lane) {
  for (std::size_t i = 0; i < n_; ++i) {
    coords_[coordinateOffset(lane, i, n_)] = kPoison;
    float_coords_[coordinateOffset(lane, i, n_)] = kFloatPoison;
  }
  if (arm_joints_kept_) {
    double* block = arm_joints_.data() + blockOfLane(lane) * 2 * n_ * kBlockLanes;
    for (std::size_t r = 0; r < 2 * n_; ++r) block[r * kBlockLanes + laneInBlock(lane)] = kPoison;
  }
  ids_[lane] = kNoId;
}

void PointBlocks::append(Id id, const double* x) {
  growToLane(end_lane_);
  writeLane(end_lane_, id, x);
  ++end_lane_;
  ++live_;
}

void PointBlocks::remove(Id id) {
  const std::size_t lane = lane_of_[id];
  lane_of_[id] = kNoLane;
  --live_;
  if (lane < ordered_blocks_ * kBlockLanes) {
    poisonLane(lane);
    ++dead_;
    return;
  }
  const std::size_t last = end_lane_ - 1;
  if (lane != last) {
    copyLane(last, lane);
    ids_[lane] = ids_[last];
    lane_of_[ids_[lane]] = static_cast<std::uint32_t>(lane);
  }
  poisonLane(last);
  end_lane_ = last;
}

void PointBlocks::gatherLive(std::vector<double>& coords, std::vector<Id>& ids) const {
  coords.clear();
  ids.clear();
  for (std::size_t lane = 0; lane < end_lane_; ++lane) {
    if (ids_[lane] == kNoId) continue;
    for (std::size_t i = 0; i < n_; ++i) coords.push_back(coords_[coordinateOffset(lane, i, n_)]);
    ids.push_back(ids_[lane]);
  }
}

void PointBlocks::assignOrdered(const std::vector<double>& coords, const std::vector<Id>& ids,
                                const std::vector<std::uint32_t>& order) {
  const std::size_t count = order.size();
  const std::size_t blocks = (count + kBlockLanes - 1) / kBlockLanes;
  coords_.assign(blocks * n_ * kBlockLanes, kPoison);
  float_coords_.assign(blocks * n_ * kBlockLanes, kFloatPoison);
  if (arm_joints_kept_) arm_joints_.assign(blocks * 2 * n_ * kBlockLanes, kPoison);
  ids_.assign(blocks * kBlockLanes, kNoId);
  for (std::size_t lane = 0; lane < count; ++lane) {
    const std::size_t source = order[lane];
    writeLane(lane, ids[source], coords.data() + source * n_);
  }
  ordered_blocks_ = blocks;
  end_lane_ = blocks * kBlockLanes;
  live_ = count;
  dead_ = 0;
}

}  // namespace fdit::nn
