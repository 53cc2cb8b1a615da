# Sources of this folder, added to fdit_viz: the 2D slice figure, its Canvas interface and its
# backends: Cairo rasterises for PNG (compressed with libdeflate), SVG is written directly.
# libdeflate compresses the PNG data (png_writer.cpp says why not libpng).
target_sources(fdit_viz PRIVATE
  arrow_placement.cpp
  arrow_scale.cpp
  cairo_canvas.cpp
  cairo_output.cpp
  canvas.cpp
  circle_stamps.cpp
  dimension_bars.cpp
  figure_annotations.cpp
  figure_marks.cpp
  figure_plan.cpp
  figure_text.cpp
  measures.cpp
  offset_canvas.cpp
  plane_to_pixel.cpp
  plot_layers.cpp
  png_writer.cpp
  slice_figure.cpp
  slice_frame.cpp
  slice_geometry.cpp
  slice_row.cpp
  svg_canvas.cpp
)
target_link_libraries(fdit_viz PRIVATE PkgConfig::CAIRO PkgConfig::DEFLATE)

# Hand-built frames for the tests, the benchmark and for looking at (not part of fdit_viz).
add_library(fdit_viz_examples STATIC examples/example_frames.cpp)
target_link_libraries(fdit_viz_examples PUBLIC fdit_viz PRIVATE fdit_warnings)
