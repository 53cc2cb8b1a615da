#include "fdit/run/plan_run.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>

namespace ob = ompl::base;

namespace fdit::run {

RunResult runPlanner(const OmplProblem& problem, ob::Planner& planner, const RunLimits& limits) {
  using Clock = std::chrono::steady_clock;
  RunResult r;
  r.seed = ompl::RNG::getSeed();
  const auto opt = problem.pdef->getOptimizationObjective();

  const Clock::time_point t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto note = [&](double cost) {
    if (!r.solutions.empty() && !(cost < r.solutions.back().second)) return;
    r.solutions.emplace_back(seconds(), cost);
    if (!r.t_init) {
      r.t_init = r.solutions.back().first;
      r.c_init = cost;
    }
  };
  problem.pdef->setIntermediateSolutionCallback([&](const ob::Planner*,
                                                    const std::vector<const ob::State*>&,
                                                    const ob::Cost cost) { note(cost.value()); });
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.time));
  const ob::PlannerTerminationCondition ptc([&] {
    const bool solved = problem.pdef->hasExactSolution();
    if (!r.t_init && solved) note(problem.pdef->getSolutionPath()->cost(opt).value());
    return Clock::now() >= deadline || (limits.stop_at_first_solution && (solved || r.t_init));
  });

  planner.setProblemDefinition(problem.pdef);
  planner.setup();
  planner.solve(ptc);
  r.wall_time = seconds();
  problem.pdef->setIntermediateSolutionCallback({});

  r.planner = planner.getName();
  r.solved = problem.pdef->hasExactSolution();
  if (r.solved) {
    const auto path = problem.pdef->getSolutionPath();
    r.c_final = path->cost(opt).value();
    if (!r.t_init) {  // a planner that reports neither way (RRT-Connect stops at its first)
      r.t_init = r.wall_time;
      r.c_init = r.c_final;
    }
    if (r.solutions.empty() || *r.c_final < r.solutions.back().second) {
      r.solutions.emplace_back(r.wall_time, *r.c_final);
    }
    auto* geometric = path->as<ompl::geometric::PathGeometric>();
    for (const ob::State* s : geometric->getStates()) {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      r.path.emplace_back(v, v + problem.scene->dimension);
    }
  } else {
    r.t_init.reset();
    r.c_init.reset();
    r.solutions.clear();  // approximate ones only
  }
  ob::PlannerData data(problem.si);
  planner.getPlannerData(data);
  r.states = data.numVertices();
  r.state_checks = problem.counters->state_checks;
  r.motion_checks = problem.counters->motion_checks;
  return r;
}

}  // namespace fdit::run
