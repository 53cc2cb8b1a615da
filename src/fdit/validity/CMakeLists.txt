fdit_add_library(validity FOLDER fdit/validity
  SOURCES box_motion.cpp box_world.cpp discrete_motion.cpp motion_checker.cpp)
