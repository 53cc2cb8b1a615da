# Slices of an R^8 run: one FDIT* query on the 8-D dividing walls, with the bar strips that
# show what a slice cannot: the ellipsoid's semi-axis and the resultant force along every axis.
# Query 434 was read off the trace: four steps, its invalid share falling 7/20 -> 0/20.
figure: r8
title: "Slices of an R^8 run (dw-r8): one query's ellipsoid, axis by axis"
caption: >-
  A 2D slice through the query vertex of an 8-D dividing-walls run. Samples within ±0.05 of
  the vertex on the six other axes are drawn in full, the rest faded. Below each plot, the bars
  give the ellipsoid's semi-axis ρ·vᵢ (orange) and the resultant force (green, signed) on every
  axis; the two the slice shows are outlined. The default slice takes the axes along which the
  ellipsoid reaches furthest.
run:
  scene: ../scenes/dw-r8.yaml
  planner: fdit
  seed: 1
  batches: 3
defaults:
  query: 434
  size: 800x900
panels:
  - name: a
    step: 0
    caption: "(a) Step 0 of 0–{last_step}, the ball: {negatives} of {k} charges invalid (Φ = {phi})."
  - name: b
    window: [-1.2, -1.6, 2.4, 2.0]
    caption: >-
      (b) Step {step} of 0–{last_step}, the chosen one: {negatives} of {k} invalid. The window
      reaches past the unit cube (dashed) to hold the stretched ellipse.
  - name: c
    dims: [0, 1]
    caption: "(c) The same step on the walls' own axes x₀–x₁."
