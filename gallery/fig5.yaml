# The paper's Fig. 5: the 2D dividing-walls and random-rectangles problems with start, goal and
# their dimensions, drawn from the runs' first batch (start and goal only) with the measures
# layer. Each panel has its own run (one batch: the scene is all it shows).
figure: fig5
title: "Fig. 5: the simulated planning problems in 2D"
caption: >-
  The problems restricted to the unit square (side length 1.0), with start and goal. (a) The
  dividing walls with gaps: three walls across x₀ (thickness 0.05, 0.1, 0.05), each cut by six
  gaps (widths 0.05, 0.03, 0.01, 0.01, 0.03, 0.05). (b) Random rectangles: 35 boxes with sides
  0.1 to 0.2 (instance 1 of 10). In R^n both span every axis but x₀ and x₁.
defaults:
  batch: 0
  layers: [+measures, -legend, -caption]
  size: 800x800
  format: [png, svg, pdf]
panels:
  - name: a
    run: {scene: ../scenes/dw-r2.yaml, planner: fdit, seed: 1, batches: 1}
    caption: "(a) Dividing Wall-gaps: walls and gaps measured, start (0.1, 0.5), goal (0.9, 0.5)."
  - name: b
    run: {scene: ../scenes/rr-r2.yaml, planner: fdit, seed: 1, batches: 1}
    caption: "(b) Random Rectangles: start (0.4, 0.4), goal (0.9, 0.9)."
