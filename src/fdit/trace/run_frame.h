#pragma once

// What a trace's records must agree with, taken from its header and the scene embedded in it,
// so that records of another run behind this header (a corridor header before another scene's
// batches) are refused instead of drawn: every sample lies within the header's bounds, and
// batch 0 holds the run's start as sample 0 and a goal state as sample 1 (docs/trace-format.md,
// "Conventions"). Every reader checks every batch record against it (TraceReader::decode).

#include <optional>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/records/events.h"

namespace fdit::trace {

class RunFrame {
 public:
  RunFrame() = default;
  // The frame of `header`; `embedded` is the scene its scene_yaml rebuilt (null when it has
  // none: then only the bounds are known).
  RunFrame(const Header& header, const scene::Scene* embedded);

  // "" when the embedded scene is the header's run (dimension and bounds, exactly as written),
  // else what differs.
  static std::string sceneMismatch(const Header& header, const scene::Scene& embedded);

  // "" when the batch fits the frame, else what does not (naming the sample).
  std::string batchMismatch(const BatchEvent& batch) const;
  // "" when a query's centre lies within the bounds.
  std::string centreMismatch(const std::vector<double>& centre) const;

 private:
  std::vector<double> lower_, upper_;
  std::optional<std::vector<double>> start_, goal_;
  double goal_tolerance_ = 0;
};

}  // namespace fdit::trace
