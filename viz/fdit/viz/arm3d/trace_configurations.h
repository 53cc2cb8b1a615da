#pragma once

// The robot configurations a trace records, for the 3D view: the embedded scene (with its
// start and goal), every sample by id (valid or not, pruned or not) and every solution's path
// as joint coordinates. Nothing here needs the planner or the original scene file: the scene
// is rebuilt from the header's scene_yaml and the coordinates come from the batch records.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/records/events.h"
#include "fdit/trace/replay.h"
#include "fdit/viz/arm3d/arm_figure.h"

namespace fdit::viz {

struct TraceSolution {
  std::size_t number = 0;  // 1 = the run's first solution
  std::size_t of = 0;      // how many the trace holds
  double wall_time = 0;    // seconds since the run began
  double cost = 0;
  std::uint32_t batch = 0;
  std::vector<trace::SampleId> ids;  // start to goal
  std::vector<Configuration> path;   // their coordinates
};

struct TraceSample {
  trace::SampleId id = trace::kNoSample;
  Configuration q;
  bool valid = true;
  std::uint32_t batch = 0;  // the batch that added it
};

class TraceConfigurations {
 public:
  // Opens the trace, rebuilds its scene and replays its records (query bodies skipped).
  // InputError when the file is not a trace, its scene cannot be rebuilt or is not a robot
  // scene, or its records contradict each other. A truncated trace opens, with a warning, and
  // offers what its whole records hold.
  explicit TraceConfigurations(const std::string& path);

  const std::string& path() const { return path_; }
  const trace::Header& header() const { return header_; }
  const scene::Scene& scene() const { return scene_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool truncated() const { return truncated_; }

  std::size_t solutionCount() const { return state_.solutions().size(); }
  // Solution `number` (1 = the first found, 0 = the last). UsageError when the trace has none
  // or no such number, saying what it has and whether it was cut short.
  TraceSolution solution(std::size_t number = 0) const;

  std::size_t sampleCount() const { return state_.samples().size(); }
  std::size_t invalidCount() const;
  // Sample `id` (UsageError when no batch of the trace added it, naming the ids it has).
  TraceSample sample(trace::SampleId id) const;

 private:
  std::string cutNote() const;

  std::string path_;
  trace::Header header_;
  scene::Scene scene_;
  trace::ReplayState state_;
  std::vector<std::string> warnings_;
  bool truncated_ = false;
};

}  // namespace fdit::viz
