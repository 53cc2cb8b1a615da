# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_robot
  SOURCES test_kinematics.cpp test_collision.cpp test_motion_bound.cpp
          test_robot_scene_file.cpp
  LIBS fdit_core)
