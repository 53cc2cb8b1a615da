# The paper's Fig. 3: three refinement steps of one FDIT* query on the narrow corridor.
# Chosen with gallery/tools/search_fig3.py (see gallery/README.md): among the queries of 80
# runs whose invalid share falls at every step from about 1/2 to below phi_max, this one ranks
# second and its vertex sits in the corridor, as the paper's does. The counts in every caption
# are read from the trace.
figure: fig3
title: "Fig. 3: search-area progression of one elliptical k-nearest query (corridor-2d)"
caption: >-
  One FDIT* neighbour query at a vertex inside the corridor, at three of its refinement steps.
  Red points are invalid samples, inside the gray walls; blue points valid samples in the free
  (white) space. Each charge in the query's set has a thin arrow, its force on the vertex
  (lengths on a log scale); the green arrow is the resultant force, which shapes the next
  step's ellipse. The paper's panels have k = 12 with 6, 4 and 1 negatives; this run's k(q) is
  the EIT* formula's for its sample count, and the counts shown are the trace's.
run:
  scene: ../scenes/corridor-2d.yaml
  planner: fdit
  seed: 14
  batches: 3
  set: {samples_per_batch: 50}
defaults:
  query: 65
  zoom: steps
  layers: [-tree, -path, -informed]
  size: 800x860
  format: [png, svg, pdf]
panels:
  - name: row
    row: true
    caption: >-
      (a)–(c) side by side over one legend, as the paper lays Fig. 3 out, on one arrow scale:
      k = {k}, negatives {negatives}, positives {positives}, Φ {phi}.
  - name: a
    step: 0
    caption: >-
      (a) Initial iteration with a circular search area: k = {k}, negative = {negatives},
      positive = {positives} (Φ = {phi}).
  - name: b
    step: 1
    caption: >-
      (b) Subsequent iteration with an elliptical search area, shaped by the resultant force
      of (a): k = {k}, negative = {negatives}, positive = {positives} (Φ = {phi}).
  - name: c
    step: 2
    caption: >-
      (c) Final iteration with a refined search area along the corridor: k = {k},
      negative = {negatives}, positive = {positives} (Φ = {phi}, below Φ_max = 0.1, so the
      refinement stops).
