#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fdit/run/ompl_problem.h"

namespace ompl::base {
class Planner;
}

namespace fdit::run {

struct RunLimits {
  double time = 1.0;  // seconds of wall time, always a bound
  // End at the first exact solution instead of optimising to the time limit (tests that ask
  // "does it solve at all" on a machine of any speed).
  bool stop_at_first_solution = false;
};

struct RunResult {
  std::string planner;
  std::uint32_t seed = 0;
  bool solved = false;            // an exact solution (reaching the goal region) exists
  std::optional<double> t_init;   // wall time of the first exact solution, seconds from start
  std::optional<double> c_init;   // its cost
  std::optional<double> c_final;  // cost of the best exact solution at the end
  // Every improvement of the best exact solution as the planner reported it: (seconds from
  // start, cost), times and costs strictly increasing and decreasing. The last is c_final; one
  // the planner did not report as it happened is entered at the end, at wall_time.
  std::vector<std::pair<double, double>> solutions;
  double wall_time = 0;      // the whole solve() call
  std::uint64_t states = 0;  // vertices in the planner's data at the end
  std::uint64_t state_checks = 0;
  std::uint64_t motion_checks = 0;
  std::vector<std::vector<double>> path;  // the final exact path, start to goal
};

// Runs a configured planner on the problem until the limits end it. t_init comes from the
// planner's intermediate-solution callback where it has one, else from polling the problem
// definition whenever the planner checks its termination condition.
RunResult runPlanner(const OmplProblem& problem, ompl::base::Planner& planner,
                     const RunLimits& limits);

}  // namespace fdit::run
