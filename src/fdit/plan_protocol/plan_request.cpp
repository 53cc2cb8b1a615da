#include "fdit/plan_protocol/plan_request.h"

#include "fdit/common/value_text.h"

namespace fdit::plan_protocol {

std::vector<std::string> planArguments(const PlanRequest& r) {
  std::vector<std::string> a{"plan"};
  if (r.json) a.push_back("--json");
  a.insert(a.end(), {"--scene", r.scene});
  if (r.instance) a.insert(a.end(), {"--instance", std::to_string(r.instance)});
  a.insert(a.end(), {"--planner", r.planner, "--seed", std::to_string(r.seed)});
  if (r.time > 0) a.insert(a.end(), {"--time", formatReal(r.time)});
  if (r.batches) a.insert(a.end(), {"--batches", std::to_string(r.batches)});
  for (const auto& [name, value] : r.settings) a.insert(a.end(), {"--set", name + "=" + value});
  if (!r.trace.empty()) a.insert(a.end(), {"--trace", r.trace});
  if (r.trace_detail != "full") a.insert(a.end(), {"--trace-detail", r.trace_detail});
  if (!r.path.empty()) a.insert(a.end(), {"--path", r.path});
  return a;
}

std::vector<std::string> planCommand(const std::string& program, const PlanRequest& request) {
  std::vector<std::string> argv = planArguments(request);
  argv.insert(argv.begin(), program);
  return argv;
}

}  // namespace fdit::plan_protocol
