# Sources of this folder, added to fdit_core.
target_sources(fdit_core PRIVATE
  baselines.cpp
  force_informed_trees.cpp
  informed/forward_queue.cpp
  informed/informed_search.cpp
  informed/neighbour_finder.cpp
  informed/reverse_queue.cpp
  informed/search_graph.cpp
  registry.cpp
)

if(FDIT_HAVE_OMPL_EIT)
  target_sources(fdit_core PRIVATE ompl_eit.cpp)
  target_compile_definitions(fdit_core PRIVATE FDIT_HAVE_OMPL_EIT)
endif()
