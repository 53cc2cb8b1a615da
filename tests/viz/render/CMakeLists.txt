# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_viz_render SOURCES test_option_text.cpp test_render_trace.cpp
  LIBS fdit::viz_render fdit_test_support_viz)
