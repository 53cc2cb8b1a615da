# The trace inspector (Dear ImGui). Its UI draws into an ImGui context and knows no window or
# GPU; two front ends put it on screen: offscreen with OSMesa (fdit inspect --screenshot, in
# `fdit`) and in a window with GLFW (fdit-inspect, a program of its own because it links libGL,
# which must stay out of an OSMesa process: TOOLCHAIN.md).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # pulls in stb, which it needs
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)

# The UI, its Canvas backend and the state it changes: no GL.
add_library(fdit_inspector STATIC
  imgui_canvas.cpp
  inspect_options.cpp
  inspector_context.cpp
  inspector_fonts.cpp
  inspector_session.cpp
  inspector_state.cpp
  inspector_ui.cpp
  polygon_fill.cpp
  trace_navigator.cpp
  ui_dimension_panel.cpp
  ui_query_panel.cpp
  ui_run_panel.cpp
  ui_slice_view.cpp
  ui_text.cpp
  ui_timeline.cpp
  ui_view_panel.cpp
)
target_link_libraries(fdit_inspector PUBLIC fdit_viz PkgConfig::IMGUI
  PRIVATE PkgConfig::FONTCONFIG fdit_warnings)

# The options both front ends take, registered with CLI11 (in a file of its own: CLI11 is slow
# to compile).
add_library(fdit_inspector_cli STATIC inspect_cli.cpp)
target_link_libraries(fdit_inspector_cli PUBLIC fdit_inspector CLI11::CLI11 PRIVATE fdit_warnings)

# Offscreen: OSMesa and our own GL 3 renderer, nothing that asks for libGL.
add_library(fdit_inspector_offscreen STATIC
  gl3_renderer.cpp
  offscreen_inspector.cpp
)
target_link_libraries(fdit_inspector_offscreen PUBLIC fdit_inspector
  PRIVATE PkgConfig::OSMESA fdit_warnings)

# The window, when GLFW is there (Debian: libglfw3-dev): ImGui's prebuilt GLFW and OpenGL 3
# backends, from libimgui.a.
find_package(glfw3 QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
if(glfw3_FOUND AND TARGET OpenGL::GL)
  add_executable(fdit-inspect app/main.cpp)
  target_link_libraries(fdit-inspect PRIVATE fdit_inspector_cli glfw OpenGL::GL fdit_warnings)
  set_target_properties(fdit-inspect PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  message(STATUS "fdit: GLFW found; building the windowed inspector fdit-inspect")
else()
  message(STATUS "fdit: GLFW or OpenGL not found (libglfw3-dev); fdit-inspect left out, "
                 "fdit inspect --screenshot still works")
endif()
