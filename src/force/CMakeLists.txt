# Sources of this folder, added to fdit_core.
target_sources(fdit_core PRIVATE
  charge_set.cpp
  coulomb.cpp
  rgg_parameters.cpp
  search_shape.cpp
)
