#pragma once

// Whole `fdit plan --json` results for the suites that read result lines and runs files
// (plan_protocol, bench): every field present, so a test changes only what it is about.

#include "fdit/plan_protocol/plan_result.h"

namespace fdit::test {

inline plan_protocol::PlanResult solvedResult() {
  plan_protocol::PlanResult r;
  r.planner = "fdit";
  r.scene = "dw-r4";
  r.seed = 3;
  r.time_limit = 0.3;
  r.solved = true;
  r.t_init = 0.01;
  r.c_init = 2.5;
  r.c_final = 1.5;
  r.solutions = {{0.01, 2.5}, {0.2, 1.5}};
  r.wall_time = 0.3;
  r.states = 10;
  r.state_checks = 400;
  r.motion_checks = 30;
  r.progress = {{"batches", std::int64_t{4}}, {"best cost", 1.5}, {"iterations", std::int64_t{9}}};
  r.parameters = {{"rewire_factor", "1.001"}, {"suboptimality_factor", "inf"}};
  return r;
}

inline plan_protocol::PlanResult unsolvedResult() {
  plan_protocol::PlanResult r = solvedResult();
  r.solved = false;
  r.t_init = r.c_init = r.c_final = std::nullopt;
  r.solutions.clear();
  r.progress = {{"best cost", nullptr}};
  return r;
}

}  // namespace fdit::test
