# The trace inspector (Dear ImGui). Its UI draws into an ImGui context and knows no window or
# GPU; two front ends put it on screen: offscreen with OSMesa (`fdit inspect --screenshot`) and
# in a window with GLFW (apps/fdit-inspect, a program of its own because it links libGL, which
# must stay out of an OSMesa process).

# The UI, its Canvas backend and the state it changes. Its 3D view calls the GL drawing code
# (../gl), which links no GL library: each front end brings its own (OSMesa, libGL, WebGL2).
# Its fonts are found through fontconfig, or in the web page, where they are embedded.
set(sources
  dot_layers.cpp dot_raster.cpp gl3_renderer.cpp imgui_canvas.cpp inspect_options.cpp inspector_context.cpp inspector_fonts.cpp
  inspector_link.cpp inspector_session.cpp inspector_state.cpp inspector_ui.cpp polygon_fill.cpp
  trace_navigator.cpp ui_dimension_panel.cpp ui_query_panel.cpp ui_run_panel.cpp
  ui_slice_view.cpp ui_text.cpp ui_timeline.cpp ui_view3d.cpp ui_view_panel.cpp)
if(FDIT_WEB)
  list(APPEND sources font_files_embedded.cpp)
else()
  list(APPEND sources font_files_fontconfig.cpp)
endif()
fdit_add_library(viz_inspector FOLDER fdit/viz/inspector SOURCES ${sources}
  PUBLIC fdit::viz_arm3d fdit::viz_common fdit::viz_gl fdit::viz_render fdit::viz_replay
         fdit::viz_slice PkgConfig::IMGUI
  PRIVATE fdit::common fdit::process $<$<NOT:$<BOOL:${FDIT_WEB}>>:PkgConfig::FONTCONFIG>)
if(FDIT_WEB)
  return()  # the page is its own front end (apps/fdit-inspect-web)
endif()

# Offscreen: OSMesa and our own GL 3 renderer (gl3_renderer.cpp, above: the web page draws with
# it too), nothing that asks for libGL. A library of its own so that the window program never
# links it.
add_library(fdit_viz_inspector_offscreen STATIC offscreen_inspector.cpp)
add_library(fdit::viz_inspector_offscreen ALIAS fdit_viz_inspector_offscreen)
target_link_libraries(fdit_viz_inspector_offscreen PUBLIC fdit::viz_inspector
  PUBLIC fdit::viz_gl PRIVATE fdit::viz_osmesa fdit_warnings)
