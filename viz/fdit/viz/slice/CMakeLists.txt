# The 2D slice figure, its Canvas interface and its backends: Cairo rasterises for PNG and PDF,
# SVG is written directly. The web inspector draws the figure on its own Canvas and has no
# Cairo: it leaves out the raster files.
set(sources
  arrow_placement.cpp arrow_scale.cpp canvas.cpp dimension_bars.cpp figure_annotations.cpp
  figure_marks.cpp figure_plan.cpp figure_text.cpp measures.cpp offset_canvas.cpp
  plane_to_pixel.cpp plot_layers.cpp slice_figure.cpp slice_frame.cpp slice_geometry.cpp
  slice_row.cpp svg_canvas.cpp)
if(NOT FDIT_WEB)
  list(APPEND sources cairo_canvas.cpp cairo_output.cpp circle_stamps.cpp raster_files.cpp)
endif()
fdit_add_library(viz_slice FOLDER fdit/viz/slice SOURCES ${sources}
  PUBLIC fdit::scene fdit::trace fdit::viz_common
  PRIVATE fdit::common $<$<NOT:$<BOOL:${FDIT_WEB}>>:PkgConfig::CAIRO>)
