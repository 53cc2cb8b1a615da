#pragma once

// A small trace of a run on the shelf scene whose every configuration the tests know, written
// as a planner would (the header embeds the scene, URDF included):
//   batch 0 (t = 0):    start 0, goal 1
//   batch 1 (t = 0.01): 2 valid (kValidMid), 3 invalid (kFoldedWrist: the forearm touches the
//                       flange housing), 4 invalid (kIntoContainer: the hand inside a container)
//   solution 1 (t = 0.02): 0, 2, 1 (the first)
//   batch 2 (t = 0.03): 5 valid (kOtherMid)
//   solution 2 (t = 0.04): 0, 5, 1
//   end (t = 0.05)

#include <cstdint>
#include <string>
#include <vector>

namespace fdit::robot::testing {

using Joints = std::vector<double>;
extern const Joints kValidMid, kFoldedWrist, kIntoContainer, kOtherMid;

// Writes the trace to `path` (any trace extension; .jsonl keeps one record a line, so a test can
// cut it between records). Returns the number of records after the header.
std::uint64_t writeShelfTrace(const std::string& path);

// The same header and a first batch on the corridor-2d box world: a trace render3d must refuse.
void writeBoxWorldTrace(const std::string& path);

}  // namespace fdit::robot::testing
