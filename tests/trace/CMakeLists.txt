# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_trace
  SOURCES test_round_trip.cpp test_truncation.cpp test_corrupt.cpp test_index.cpp
          test_replay.cpp test_trace_cli.cpp
  LIBS fdit_all_core nlohmann_json::nlohmann_json)
add_dependencies(fdit_test_trace fdit)  # the CLI suite runs the fdit executable
