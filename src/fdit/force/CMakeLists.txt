fdit_add_library(force FOLDER fdit/force
  SOURCES charge_set.cpp coulomb.cpp rgg_parameters.cpp search_shape.cpp)
