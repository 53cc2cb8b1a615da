#pragma once

#include <cstddef>

namespace fdit::nn {

// Points are stored in blocks of kBlockLanes: within a block, axis-major (all lanes' axis 0,
// then all lanes' axis 1, ...). A distance kernel then runs one lane per point across the
// block, which the compiler vectorises while each point's sum still runs over the axes in
// order, exactly as Metric::squaredDistance does. A k-d tree leaf is one block. 32 lanes
// measured best of 16 / 32 / 64 (Euclidean k-NN, k = 20, N = 1e5: in R^4 about 10% ahead of
// both, in R^8 and R^12 level with 64 and 1.4-1.7x ahead of 16).
constexpr std::size_t kBlockLanes = 32;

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
