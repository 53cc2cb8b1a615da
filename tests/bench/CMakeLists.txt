# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_bench SOURCES test_cost_curves.cpp test_campaign.cpp test_ompl_log.cpp test_rank_test.cpp
  test_table_report.cpp
  LIBS fdit::bench fdit::common nlohmann_json::nlohmann_json)
