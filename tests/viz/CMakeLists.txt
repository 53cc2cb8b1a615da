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

# Trace -> frame -> image: moments, `fdit render`'s requests and option text.
fdit_add_test(fdit_test_viz_render
  SOURCES
    known_frames.cpp
    known_trace.cpp
    png_pixels.cpp
    svg_scan.cpp
    test_option_text.cpp
    test_render_trace.cpp
    test_trace_frames.cpp
  LIBS fdit_viz PkgConfig::CAIRO)

# `fdit render` and `fdit gallery` run as a user runs them.
fdit_add_test(fdit_test_viz_cli
  SOURCES
    known_frames.cpp
    known_trace.cpp
    png_pixels.cpp
    test_gallery_cli.cpp
    test_gallery_render3d.cpp
    test_render_cli.cpp
  LIBS fdit_viz PkgConfig::CAIRO)
