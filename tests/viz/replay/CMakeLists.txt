# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_viz_replay SOURCES test_trace_frames.cpp
  LIBS fdit::viz_replay fdit_test_support_viz)
