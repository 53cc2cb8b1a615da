# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_nn
  SOURCES brute_force.cpp test_metric.cpp test_point_index.cpp
  LIBS fdit_all_core)
fdit_add_test(fdit_test_force
  SOURCES test_coulomb.cpp test_search_shape.cpp test_rgg_parameters.cpp
  LIBS fdit_all_core)
