# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
# Its state moves, its canvas, its input and its headless screenshot.
fdit_add_test(fdit_test_viz_inspector
  SOURCES test_dot_raster.cpp test_imgui_canvas.cpp test_inspector_input.cpp test_inspector_link.cpp
          test_inspector_screenshot.cpp test_inspector_view3d.cpp test_polygon_fill.cpp
          test_trace_navigator.cpp
  LIBS fdit::viz_inspector_offscreen fdit::viz_osmesa fdit_test_support_viz)
