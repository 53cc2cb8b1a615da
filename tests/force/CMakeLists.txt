# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_force
  SOURCES test_coulomb.cpp test_search_shape.cpp test_rgg_parameters.cpp
  LIBS fdit::force)
