# Test suites of this area (see fdit_add_test in ../CMakeLists.txt).
fdit_add_test(fdit_test_viz_slice
  SOURCES
    known_frames.cpp
    png_pixels.cpp
    svg_scan.cpp
    test_example_frames.cpp
    test_plane_to_pixel.cpp
    test_slice_frame.cpp
    test_slice_geometry.cpp
    test_slice_png.cpp
    test_slice_svg.cpp
  LIBS fdit_viz fdit_viz_examples PkgConfig::CAIRO)
