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
  LIBS fdit_all_viz  PkgConfig::CAIRO)

# Trace -> frame -> image: moments, `fdit render`'s requests and option text.
fdit_add_test(fdit_test_viz_render
  SOURCES
    known_frames.cpp
    known_trace.cpp
    png_pixels.cpp
    svg_scan.cpp
    test_bench_figure.cpp
    test_option_text.cpp
    test_render_trace.cpp
    test_trace_frames.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)

# `fdit render` and `fdit gallery` run as a user runs them.
fdit_add_test(fdit_test_viz_cli
  SOURCES
    known_frames.cpp
    known_trace.cpp
    png_pixels.cpp
    test_gallery_cli.cpp
    test_gallery_render3d.cpp
    test_render_cli.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)

# The inspector (Dear ImGui): its state moves, its canvas, its input and its headless screenshot.
fdit_add_test(fdit_test_viz_inspector
  SOURCES
    known_frames.cpp
    known_trace.cpp
    png_pixels.cpp
    test_imgui_canvas.cpp
    test_inspector_input.cpp
    test_inspector_screenshot.cpp
    test_polygon_fill.cpp
    test_trace_navigator.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)

# `fdit inspect --screenshot` and the fdit-inspect window as a user runs them.
fdit_add_test(fdit_test_viz_inspect_cli
  SOURCES
    known_frames.cpp
    known_trace.cpp
    png_pixels.cpp
    test_inspect_cli.cpp
  LIBS fdit_all_viz PkgConfig::CAIRO)
add_dependencies(fdit_test_viz_inspect_cli fdit)
if(TARGET fdit-inspect)
  target_compile_definitions(fdit_test_viz_inspect_cli PRIVATE
    FDIT_INSPECT_BINARY="$<TARGET_FILE:fdit-inspect>")
  add_dependencies(fdit_test_viz_inspect_cli fdit-inspect)
endif()
