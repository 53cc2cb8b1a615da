# The 2D slice figure, its Canvas interface and its backends: Cairo rasterises for PNG, SVG is
# written directly.
fdit_add_library(viz_slice FOLDER fdit/viz/slice
  SOURCES arrow_placement.cpp arrow_scale.cpp cairo_canvas.cpp cairo_output.cpp canvas.cpp
          circle_stamps.cpp dimension_bars.cpp figure_annotations.cpp figure_marks.cpp
          figure_plan.cpp figure_text.cpp measures.cpp offset_canvas.cpp plane_to_pixel.cpp
          plot_layers.cpp slice_figure.cpp slice_frame.cpp slice_geometry.cpp slice_row.cpp
          svg_canvas.cpp
  PUBLIC fdit::scene fdit::trace fdit::viz_common
  PRIVATE fdit::common PkgConfig::CAIRO)
