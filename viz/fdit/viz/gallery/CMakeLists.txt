# `fdit gallery`: recipes, panel kinds, runs and their cache, index.html.
fdit_add_library(viz_gallery FOLDER fdit/viz/gallery
  SOURCES gallery.cpp index_html.cpp panel_kinds.cpp recipe.cpp
          render3d_panel.cpp run_spec.cpp slice_panel.cpp
  PUBLIC fdit::common
  PRIVATE fdit::plan_protocol fdit::process fdit::scene fdit::trace fdit::viz_arm3d fdit::viz_common fdit::viz_render
          fdit::viz_replay nlohmann_json::nlohmann_json)
