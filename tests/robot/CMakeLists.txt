# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_robot
  SOURCES test_kinematics.cpp test_collision.cpp test_motion_bound.cpp
          test_robot_scene_file.cpp
  LIBS fdit_all_core)
# The 3D view; pixels are read back with the slice tests' PNG reader (Cairo).
fdit_add_test(fdit_test_arm_view
  SOURCES test_arm_view.cpp ${PROJECT_SOURCE_DIR}/tests/viz/png_pixels.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)
fdit_add_test(fdit_test_render3d_cli
  SOURCES test_render3d_cli.cpp ${PROJECT_SOURCE_DIR}/tests/viz/png_pixels.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)
add_dependencies(fdit_test_render3d_cli fdit)
# render3d drawing from traces (a known trace of the shelf scene, written by robot_trace.cpp).
fdit_add_test(fdit_test_render3d_trace
  SOURCES test_render3d_trace.cpp robot_trace.cpp ${PROJECT_SOURCE_DIR}/tests/viz/png_pixels.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)
add_dependencies(fdit_test_render3d_trace fdit)
