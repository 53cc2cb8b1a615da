#pragma once

// What a parent process asks `fdit plan` for, and the command line that asks it. The campaign
// runner, the gallery and any script-like caller build their children's argv here, so the
// options they spell are the ones `fdit plan` defines (apps/fdit/cmd_plan.cpp binds its options
// to the same fields).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fdit::plan_protocol {

struct PlanRequest {
  std::string scene;             // --scene
  int instance = 0;              // --instance; 0: the scene's default
  std::string planner = "fdit";  // --planner
  std::uint32_t seed = 1;        // --seed
  double time = 0;               // --time, seconds; 0: the scene's time limit
  unsigned batches = 0;          // --batches; 0: no batch limit
  std::vector<std::pair<std::string, std::string>> settings;  // --set name=value, in order
  bool json = false;                  // --json: answer with one result line (plan_result.h)
  std::string trace;                  // --trace FILE; empty: none
  std::string trace_detail = "full";  // --trace-detail
  std::string path;                   // --path FILE; empty: none
};

// The arguments after the program's name: "plan", then every option that differs from its
// default, in a fixed order; real numbers in the shortest text that reads back exactly.
std::vector<std::string> planArguments(const PlanRequest& request);

// `program` followed by planArguments(request): a child's whole argv.
std::vector<std::string> planCommand(const std::string& program, const PlanRequest& request);

}  // namespace fdit::plan_protocol
