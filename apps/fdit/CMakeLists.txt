# The one `fdit` executable: a thin layer of subcommands over the libraries.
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
target_link_libraries(fdit PRIVATE
  fdit::cli fdit::run fdit::planners fdit::trace fdit::scene fdit::bench fdit::process
  fdit::viz_render fdit::viz_gallery fdit::viz_arm3d fdit::viz_osmesa fdit::viz_render3d fdit::viz_plots
  fdit::viz_inspector_offscreen
  Threads::Threads CLI11::CLI11 nlohmann_json::nlohmann_json fdit_warnings)
# CLI11 costs seconds per translation unit; compile it once.
target_precompile_headers(fdit PRIVATE <CLI/CLI.hpp>)
set_target_properties(fdit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
