# Sources of this folder, added to fdit_viz: `fdit gallery` (recipes, panel kinds, runs and
# their cache, the job pool, index.html).
target_sources(fdit_viz PRIVATE
  gallery.cpp
  index_html.cpp
  job_pool.cpp
  panel_kinds.cpp
  read_file.cpp
  recipe.cpp
  render3d_panel.cpp
  run_spec.cpp
  slice_panel.cpp
)
