#pragma once

// The header of a run's trace, filled from the scene and the run's settings.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/records/events.h"

namespace fdit::trace {

struct RunSettings {
  std::string planner;  // registry name
  std::vector<std::pair<std::string, std::string>> parameters;
  std::uint32_t seed = 0;
  double time_limit = 0;
  std::uint32_t batch_limit = 0;
};

// Everything but `detail` (the writer sets it): tool version, the git commit this build was
// configured from (empty when unknown), the scene's path, hash and expanded YAML, bounds, and
// the start time (now, UTC, ISO 8601).
Header makeHeader(const scene::Scene& scene, const RunSettings& run);

// This build's version and commit, as makeHeader writes them.
const char* toolVersion();
const char* gitCommit();

}  // namespace fdit::trace
