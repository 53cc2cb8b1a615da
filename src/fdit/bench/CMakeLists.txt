# Benchmark campaigns and their results as data: no planner, no OMPL (the runs are `fdit plan`
# processes, started through fdit::process). Campaign files name scenes, which are read for
# their names and time limits.
fdit_add_library(bench FOLDER fdit/bench
  SOURCES bench_record.cpp benchmark.cpp campaign.cpp campaign_runner.cpp cost_curves.cpp
          machine.cpp ompl_log.cpp rank_test.cpp runs_file.cpp table_report.cpp
  PUBLIC fdit::plan_protocol
  PRIVATE fdit::common fdit::scene fdit::process nlohmann_json::nlohmann_json)
