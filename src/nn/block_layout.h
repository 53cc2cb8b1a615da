#pragma once

#include <cstddef>

namespace fdit::nn {

// Points are stored in blocks of kBlockLanes: within a block, axis-major (all lanes' axis 0,
// then all lanes' axis 1, ...). A distance kernel then runs one lane per point across the
// block, which the compiler vectorises while each point's sum still runs over the axes in
// order, exactly as Metric::squaredDistance does. A k-d tree leaf is one block. 16 lanes
// measured fastest of 8 / 16 / 32 (bench/knn_bench.cpp).
constexpr std::size_t kBlockLanes = 16;

inline std::size_t blockOfLane(std::size_t lane) {
  return lane / kBlockLanes;
}
inline std::size_t laneInBlock(std::size_t lane) {
  return lane % kBlockLanes;
}
// Offset of (lane, axis) in the coordinate array of a store of dimension n.
inline std::size_t coordinateOffset(std::size_t lane, std::size_t axis, std::size_t n) {
  return (blockOfLane(lane) * n + axis) * kBlockLanes + laneInBlock(lane);
}

}  // namespace fdit::nn
