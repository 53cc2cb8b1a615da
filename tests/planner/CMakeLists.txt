# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_search_parts SOURCES test_queues.cpp test_neighbour_finder.cpp LIBS fdit_all_core)
fdit_add_test(fdit_test_planner SOURCES test_planner_solves.cpp test_planner_decisions.cpp LIBS fdit_all_core)
