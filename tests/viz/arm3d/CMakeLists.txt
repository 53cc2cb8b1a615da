# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
# The 3D view; pixels are read back with the PNG reader of tests/support.
fdit_add_test(fdit_test_viz_arm3d SOURCES test_arm_view.cpp test_query_view.cpp test_render3d_trace.cpp
  test_unit_meshes.cpp
  LIBS fdit::viz_arm3d fdit::viz_osmesa fdit::viz_replay fdit::scene fdit_test_support fdit_test_support_viz)
