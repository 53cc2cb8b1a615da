# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_plan_protocol SOURCES test_plan_request.cpp test_plan_result.cpp
  LIBS fdit::plan_protocol nlohmann_json::nlohmann_json)
