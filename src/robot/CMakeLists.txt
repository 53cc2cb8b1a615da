# Sources of this folder, added to fdit_core: the robot model (urdfdom), forward kinematics,
# FCL collision checking and the `robot:` section of scene files.
target_sources(fdit_core PRIVATE
  forward_kinematics.cpp
  motion_bound.cpp
  robot_checker.cpp
  robot_collision.cpp
  robot_model.cpp
  robot_scene_file.cpp
  robot_task.cpp
)
# FCL and urdfdom stay private: their headers appear only in robot_collision.cpp and
# robot_model.cpp.
target_link_libraries(fdit_core PRIVATE fcl urdfdom::urdfdom_model)
