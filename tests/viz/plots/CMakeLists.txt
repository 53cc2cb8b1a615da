# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_viz_plots SOURCES test_bench_figure.cpp
  LIBS fdit::viz_plots fdit_test_support_viz)
