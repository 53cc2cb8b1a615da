# The offscreen 3D view of robot scenes, on OSMesa only (see ../gl).
fdit_add_library(viz_arm3d FOLDER fdit/viz/arm3d
  SOURCES arm_figure.cpp camera.cpp draw_list.cpp offscreen_view.cpp trace_configurations.cpp
          unit_meshes.cpp
  PUBLIC fdit::robot fdit::scene fdit::trace fdit::viz_common
  PRIVATE fdit::common fdit::viz_gl fdit::viz_replay PkgConfig::OSMESA)
