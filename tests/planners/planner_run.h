#pragma once

#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fdit/planners/registry.h"
#include "fdit/run/plan_run.h"
#include "fdit/scene/scene_file.h"
#include "support/recording_observer.h"

namespace fdit {

inline std::shared_ptr<const scene::Scene> shippedScene(const std::string& name) {
  return std::make_shared<const scene::Scene>(
      scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/" + name + ".yaml"));
}

struct TracedRun {
  run::RunResult result;
  RecordingObserver observer;
};

// Parameters in the order they are set (`variant` sets several rows: what follows it wins).
using Params = std::vector<std::pair<std::string, std::string>>;

// One run of a registered planner with parameters, observed.
inline std::unique_ptr<TracedRun> tracedRun(const std::shared_ptr<const scene::Scene>& scene,
                                            const std::string& planner_name, double time,
                                            const Params& params = {}) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto run = std::make_unique<TracedRun>();
  run::OmplProblem problem = run::makeOmplProblem(scene);
  auto planner = planners::makePlanner(planner_name, problem.si);
  for (const auto& [k, v] : params) planners::setPlannerParameter(*planner, k, v);
  planners::attachObserver(*planner, &run->observer);
  run->result = run::runPlanner(problem, *planner, {time});
  return run;
}

}  // namespace fdit
