# `fdit COMMAND`: one entry point over three programs (programs.h). fdit runs plan, scene, trace
# and bench and links nothing that draws; fdit-draw runs render, gallery and bench with --plots
# (Cairo, no OSMesa, GL or libLLVM); fdit-draw3d runs render3d and inspect (OSMesa). A program
# execs the one that runs a command not its own. Building fdit builds all three.
#
# The commands both programs share (and those only fdit has; a program links only the objects
# it calls), the command table and main's error handling.
add_library(fdit_commands STATIC programs.cpp cmd_bench.cpp cmd_plan.cpp cmd_scene.cpp
                                 cmd_trace.cpp)
target_include_directories(fdit_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdit_commands
  PUBLIC fdit::cli CLI11::CLI11
  PRIVATE fdit::run fdit::planners fdit::plan_protocol fdit::trace fdit::scene fdit::bench
          fdit::process fdit::common
          Threads::Threads nlohmann_json::nlohmann_json fdit_warnings)
# CLI11 costs seconds per translation unit; compile it once.
target_precompile_headers(fdit_commands PRIVATE <CLI/CLI.hpp>)
if(FDIT_VIZ)  # on the one file that needs it, so that fdit-draw can reuse the header
  set_source_files_properties(programs.cpp PROPERTIES COMPILE_DEFINITIONS
                              "FDIT_DRAWING_PROGRAM=\"fdit-draw\";FDIT_DRAWING_3D_PROGRAM=\"fdit-draw3d\"")
endif()

add_executable(fdit main.cpp)
target_link_libraries(fdit PRIVATE fdit_commands fdit_warnings)
set_target_properties(fdit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(FDIT_VIZ)
  # 2D: nothing here may link OSMesa or GL (tests/apps/test_programs_cli.cpp checks what it
  # loads); the gallery starts its 3D children in fdit-draw3d.
  add_executable(fdit-draw draw_main.cpp bench_plots.cpp cmd_gallery.cpp cmd_render.cpp)
  target_link_libraries(fdit-draw PRIVATE
    fdit_commands fdit::bench fdit::scene fdit::process fdit::viz_render fdit::viz_gallery
    fdit::viz_plots CLI11::CLI11 fdit_warnings)
  target_precompile_headers(fdit-draw REUSE_FROM fdit_commands)
  set_target_properties(fdit-draw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

  # 3D and the inspector: OSMesa (and libLLVM through it), never libGL (docs/design.md).
  add_executable(fdit-draw3d draw3d_main.cpp cmd_inspect.cpp cmd_render3d.cpp)
  target_link_libraries(fdit-draw3d PRIVATE
    fdit_commands fdit::inspect_cli fdit::scene fdit::robot fdit::process fdit::viz_render
    fdit::viz_arm3d fdit::viz_osmesa fdit::viz_render3d fdit::viz_inspector_offscreen
    CLI11::CLI11 fdit_warnings)
  target_precompile_headers(fdit-draw3d REUSE_FROM fdit_commands)
  set_target_properties(fdit-draw3d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  add_dependencies(fdit fdit-draw fdit-draw3d)
endif()
