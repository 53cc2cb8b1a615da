# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_viz_gallery SOURCES test_gallery_render3d.cpp
  LIBS fdit::viz_gallery fdit::viz_arm3d fdit::viz_osmesa fdit_test_support_viz)
