// A plain OMPL program: its own state space, bounds and validity checker, planned with FDIT*
// from the installed fdit package, and traced through the planner's observer seam so that
// `fdit render`, `fdit inspect` and `fdit trace` can replay the run.
//
//   ompl-user TRACE [SEED]    e.g.  ompl-user run.fdtrace 7 && fdit render run.fdtrace --final
//   --out run.png

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "fdit/planners/force_informed_trees.h"
#include "fdit/planners/registry.h"
#include "fdit/scene/scene.h"
#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"

namespace ob = ompl::base;

namespace {

// The world: the unit square with a wall across the middle and a gap near its top.
bool inWall(double x, double y) {
  return x >= 0.45 && x <= 0.55 && y <= 0.8;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TRACE [SEED]\n", argv[0]);
    return 2;
  }
  const std::string trace_path = argv[1];
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10)) : 1;
  ompl::RNG::setSeed(seed);

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* s) {
    const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return !inWall(q[0], q[1]);
  });
  si->setStateValidityCheckingResolution(0.001);
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = 0.1;
  start[1] = 0.1;
  goal[0] = 0.9;
  goal[1] = 0.1;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, 0.001);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  // FDIT* (the elliptical neighbour search on the project's EIT* core); kKnn would be EIT*.
  auto planner = std::make_shared<fdit::planners::ForceInformedTrees>(
      si, fdit::planners::NeighbourSearch::kElliptical);
  // Typed settings, checked against each parameter's range when set (by name and text, through
  // planner->params().setParam("max_batches", "5"), is the same).
  const unsigned batches = 5;  // a short run that ends the same on every machine
  fdit::planners::Settings settings = planner->settings();
  settings.core.max_batches = batches;
  planner->setSettings(settings);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // The trace describes the world for the renderers: its bounds, start, goal and the wall as a
  // box (the planner itself only ever asks the validity checker above).
  fdit::scene::Scene scene;
  scene.name = "ompl-user";
  scene.dimension = 2;
  scene.lower = {0, 0};
  scene.upper = {1, 1};
  scene.start = {0.1, 0.1};
  scene.goal = {0.9, 0.1};
  scene.obstacles.push_back({{0.45, 0.0}, {0.55, 0.8}, "wall"});
  fdit::trace::RunSettings run;
  run.planner = "fdit";
  run.parameters = fdit::planners::plannerParameters(*planner);
  run.seed = seed;
  run.time_limit = 10;
  run.batch_limit = batches;
  fdit::trace::TraceWriter writer(trace_path, fdit::trace::makeHeader(scene, run));
  planner->setObserver(&writer);

  const ob::PlannerStatus status = planner->solve(10.0);
  writer.close();
  std::printf("%s, cost %.6g, %llu queries, trace %s\n", status.asString().c_str(),
              planner->bestCost(), static_cast<unsigned long long>(planner->queryCount()),
              trace_path.c_str());
  return status == ob::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
