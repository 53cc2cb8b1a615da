# The `fdit plan` child-process protocol, in one place: the command line that asks for a run
# (PlanRequest -> argv) and the result line `fdit plan --json` answers with (a strict codec).
# fdit plan writes the line; the campaign runner, the bench records and the gallery build their
# children's command lines and read the answers through it. No planner, no OMPL.
fdit_add_library(plan_protocol FOLDER fdit/plan_protocol
  SOURCES plan_request.cpp plan_result.cpp
  PRIVATE fdit::common nlohmann_json::nlohmann_json)
