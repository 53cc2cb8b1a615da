# Sources of this folder, added to fdit_viz: benchmark plots (the paper's Fig. 6), drawn on
# the slice figure's Canvas, so PNG and SVG come from one drawing.
target_sources(fdit_viz PRIVATE bench_figure.cpp)
