# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_search_parts
  SOURCES test_queues.cpp test_edge_memory.cpp test_neighbour_finder.cpp test_parameter_docs.cpp
          test_parameter_table.cpp
  LIBS fdit::planners)
fdit_add_test(fdit_test_planners
  SOURCES test_planner_solves.cpp test_planner_decisions.cpp test_baselines.cpp
          test_planner_parameters.cpp
  LIBS fdit::planners fdit::run fdit::scene)
