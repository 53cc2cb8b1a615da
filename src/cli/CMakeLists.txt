# The one `fdit` executable: a thin layer of subcommands over fdit_core and fdit_viz.
add_executable(fdit
  main.cpp
  cmd_bench.cpp
  cmd_gallery.cpp
  cmd_inspect.cpp
  cmd_plan.cpp
  cmd_render.cpp
  cmd_render3d.cpp
  cmd_scene.cpp
  cmd_trace.cpp
)
target_link_libraries(fdit PRIVATE fdit_core fdit_viz fdit_inspector_cli fdit_inspector_offscreen Threads::Threads CLI11::CLI11 nlohmann_json::nlohmann_json fdit_warnings)
# CLI11 costs seconds per translation unit; compile it once.
target_precompile_headers(fdit PRIVATE <CLI/CLI.hpp>)
set_target_properties(fdit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
