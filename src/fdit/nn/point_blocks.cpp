#include "fdit/nn/point_blocks.h"

#include <limits>

namespace fdit::nn {
namespace {
const double kPoison = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void PointBlocks::coordinates(Id id, double* out) const {
  const std::size_t lane = lane_of_[id];
  for (std::size_t i = 0; i < n_; ++i) out[i] = coords_[coordinateOffset(lane, i, n_)];
}

void PointBlocks::reserve(std::size_t points) {
  const std::size_t blocks = (points + kBlockLanes - 1) / kBlockLanes + 1;
  coords_.reserve(blocks * n_ * kBlockLanes);
  ids_.reserve(blocks * kBlockLanes);
}

void PointBlocks::growToLane(std::size_t lane) {
  while (ids_.size() <= lane) {
    coords_.resize(coords_.size() + n_ * kBlockLanes, kPoison);
    ids_.resize(ids_.size() + kBlockLanes, kNoId);
  }
}

void PointBlocks::writeLane(std::size_t lane, Id id, const double* x) {
  for (std::size_t i = 0; i < n_; ++i) coords_[coordinateOffset(lane, i, n_)] = x[i];
  ids_[lane] = id;
  if (id >= lane_of_.size()) lane_of_.resize(static_cast<std::size_t>(id) + 1, kNoLane);
  lane_of_[id] = static_cast<std::uint32_t>(lane);
}

void PointBlocks::poisonLane(std::size_t lane) {
  for (std::size_t i = 0; i < n_; ++i) coords_[coordinateOffset(lane, i, n_)] = kPoison;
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
    for (std::size_t i = 0; i < n_; ++i) {
      coords_[coordinateOffset(lane, i, n_)] = coords_[coordinateOffset(last, i, n_)];
    }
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
