# `fdit render3d --query`: a trace's query steps in 3D, offscreen. A library of its own because
# it links OSMesa, which the inspector's window program must never see (../osmesa).
fdit_add_library(viz_render3d FOLDER fdit/viz/render3d SOURCES query_render.cpp
  PUBLIC fdit::viz_arm3d fdit::viz_osmesa fdit::viz_render
  PRIVATE fdit::common fdit::viz_replay)
