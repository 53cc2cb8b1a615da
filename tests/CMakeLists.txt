include(GoogleTest)

# Every core library, and every drawing one (until each suite names its own).
add_library(fdit_all_core INTERFACE)
target_link_libraries(fdit_all_core INTERFACE fdit::common fdit::nn fdit::force fdit::validity
  fdit::robot fdit::scene fdit::trace fdit::planners fdit::run fdit::bench fdit_test_support)
add_library(fdit_all_viz INTERFACE)
target_link_libraries(fdit_all_viz INTERFACE fdit_all_core fdit::viz_common fdit::viz_gl
  fdit::viz_slice fdit::viz_replay fdit::viz_arm3d fdit::viz_render fdit::viz_plots
  fdit::viz_gallery fdit::viz_inspector fdit::viz_inspector_offscreen fdit::cli fdit_viz_examples)

# fdit_add_test(<name> SOURCES <files...> [LIBS <targets...>]): one GoogleTest executable whose
# cases ctest discovers. Tests run from the source tree so they can read scenes/ and fixtures.
function(fdit_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main fdit_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FDIT_BINARY="$<TARGET_FILE:fdit>")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)     # scenes, generators, validity, baselines, CLI
add_subdirectory(nn)       # nearest-neighbour indices, force maths
add_subdirectory(planner)  # EIT* core and FDIT*
add_subdirectory(trace)    # trace round trips, truncation, determinism
add_subdirectory(viz)      # what the 2D figures show
add_subdirectory(robot)    # kinematics, collision, 3D view
