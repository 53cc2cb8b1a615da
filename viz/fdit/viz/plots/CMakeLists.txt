# Benchmark plots (the paper's Fig. 6), drawn on the slice figure's Canvas, so PNG and SVG come
# from one drawing.
fdit_add_library(viz_plots FOLDER fdit/viz/plots SOURCES bench_figure.cpp
  PUBLIC fdit::bench fdit::viz_slice
  PRIVATE fdit::common)
