# What the 3D view of a robot scene shows, as DrawLists (../gl draws them): configurations,
# paths, a query's step; the captions, legends and bars around the picture (on a Canvas, as the
# 2D figures). No GL here, so the window and the browser can build their views from it. The
# pages as images (query_compose.cpp) need Cairo, which the web build has not.
set(sources
  arm_figure.cpp camera.cpp query_figure.cpp query_view.cpp tool_motion.cpp
  trace_configurations.cpp)
if(NOT FDIT_WEB)
  list(APPEND sources query_compose.cpp)
endif()
fdit_add_library(viz_arm3d FOLDER fdit/viz/arm3d SOURCES ${sources}
  PUBLIC fdit::robot fdit::scene fdit::trace fdit::viz_common fdit::viz_gl fdit::viz_slice
  PRIVATE fdit::common fdit::viz_replay)
