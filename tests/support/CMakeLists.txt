# A synthetic but well-formed trace (random queries, steps and charges), for round trips and
# the trace benchmark.
add_library(fdit_test_support STATIC synthetic_trace.cpp)
target_include_directories(fdit_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fdit_test_support PUBLIC fdit::trace PRIVATE fdit::common fdit_warnings)
