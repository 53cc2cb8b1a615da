#pragma once

// A small trace whose every position the tests know: the run behind test::knownCorridor(),
// on the shipped corridor-2d scene (whose walls are the frame's), written as a planner would.
//   batch 0 (t = 0):    start 0, goal 1
//   batch 1 (t = 0.01): every other sample of knownCorridor()
//   query 5 (batch 1):  knownCorridor()'s query at vertex 2, one step; then tree adds 0-20,
//                       0-2, 2-23, 23-1 and the solution 0, 2, 23, 1 (t = 0.03)
//   batch 2 (t = 0.05): prunes 22, adds 30 at (0.8, 0.2); query 6 at vertex 23, two steps
//   end (t = 0.06)

#include <string>

#include "fdit/viz/slice/slice_frame.h"

namespace fdit::viz::test {

inline constexpr std::uint64_t kKnownQuery = 5, kLaterQuery = 6;
inline constexpr trace::SampleId kPrunedInBatch2 = 22, kAddedInBatch2 = 30;

// Writes the trace to `path` (any trace extension); returns the number of records. The header
// says the run had a batch limit of 2 (the deterministic mode), or none with 0.
std::uint64_t writeKnownTrace(const std::string& path, std::uint32_t batch_limit = 2);

// A scratch path for a file of the running test: in FDIT_TEST_OUTPUT_DIR when set (to keep
// the images), else the test temp folder, named "fdit-viz-<suite>-<test>-<name>" so tests
// that ctest runs side by side never share a file.
std::string outputPath(const std::string& name);

}  // namespace fdit::viz::test
