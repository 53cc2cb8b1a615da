# Fixtures the suites share, and the benchmarks too: a synthetic but well-formed trace
# (random queries, steps and charges) and a known trace of the shelf scene.
add_library(fdit_test_support STATIC robot_trace.cpp synthetic_trace.cpp)
target_include_directories(fdit_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fdit_test_support PUBLIC fdit::trace fdit::scene PRIVATE fdit::common fdit_warnings)

# What a figure shows: PNG pixels (read back with Cairo), SVG elements, known frames and traces.
if(FDIT_BUILD_TESTS AND FDIT_VIZ)
  add_library(fdit_test_support_viz STATIC known_frames.cpp known_trace.cpp png_pixels.cpp
                                           svg_scan.cpp svg_text_box.cpp)
  target_include_directories(fdit_test_support_viz PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(fdit_test_support_viz PUBLIC fdit::viz_slice fdit::scene fdit::trace
    PkgConfig::CAIRO PRIVATE fdit::common fdit_warnings)
endif()
