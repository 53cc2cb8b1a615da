# The planners see the nearest-neighbour and force maths and the trace's record types
# (trace_records, not the trace files); they know nothing of scenes, files or drawing, and
# tests/flow fails if a planner source can include one of their headers.
set(sources
  baselines.cpp force_informed_trees.cpp parameter_table.cpp registry.cpp
  informed/edge_memory.cpp informed/forward_queue.cpp informed/informed_search.cpp informed/neighbour_finder.cpp
  informed/reverse_queue.cpp informed/search_graph.cpp)
if(FDIT_HAVE_OMPL_EIT)
  list(APPEND sources ompl_eit.cpp)
endif()
fdit_add_library(planners FOLDER fdit/planners SOURCES ${sources}
  PUBLIC fdit_ompl fdit::common fdit::force fdit::nn fdit::trace_records)
if(FDIT_HAVE_OMPL_EIT)
  target_compile_definitions(fdit_planners PRIVATE FDIT_HAVE_OMPL_EIT)
endif()
