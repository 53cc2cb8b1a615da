# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
# The shelf scene is read through the scene stage, which is how a robot is loaded.
fdit_add_test(fdit_test_robot
  SOURCES test_kinematics.cpp test_collision.cpp test_motion_bound.cpp
  LIBS fdit::robot fdit::scene fdit::common)
