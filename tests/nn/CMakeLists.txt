# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_nn
  SOURCES brute_force.cpp test_metric.cpp test_point_index.cpp test_result_sort.cpp
  LIBS fdit::nn fdit::force fdit::common)
