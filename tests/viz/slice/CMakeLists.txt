# Test suites of this stage (fdit_add_test: ../CMakeLists.txt).
fdit_add_test(fdit_test_viz_slice
  SOURCES test_plane_to_pixel.cpp test_slice_dots.cpp test_slice_frame.cpp test_slice_geometry.cpp
          test_slice_pdf.cpp test_slice_png.cpp test_slice_svg.cpp
  LIBS fdit::viz_slice fdit_test_support_viz)
