# Benchmark results as data: no planner, no OMPL (the runs are `fdit plan` processes).
fdit_add_library(bench FOLDER fdit/bench SOURCES bench_record.cpp benchmark.cpp cost_curves.cpp
  PRIVATE fdit::common nlohmann_json::nlohmann_json)
