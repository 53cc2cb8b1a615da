# The paper's Fig. 2: plain k-nearest (the query's first step, a ball) against the elliptical
# k-nearest it refines into, on one 2D dividing-walls run after its first solution. Query 187
# was read off the run's trace: after the first solution, with three steps and a large fall of
# the invalid share.
figure: fig2
title: "Fig. 2: KNN vs elliptical-KNN in one FDIT* run (dw-r2)"
caption: >-
  One neighbour query of an FDIT* run on the 2D dividing walls, after the first solution:
  thin black lines are the forward tree, magenta the current path (the first solution, refined
  once), the dashed ellipse the informed set. Blue dots are valid and red dots invalid samples;
  the orange ellipse is the query's search area, each charge's arrow its force on the vertex and
  the green arrow the resultant. KNN is the first step (a ball); elliptical-KNN the step whose
  charges became the neighbours.
run:
  scene: ../scenes/dw-r2.yaml
  planner: fdit
  seed: 1
  batches: 2
defaults:
  query: 187
  size: 800x860
panels:
  - name: a
    step: 0
    caption: "(a) KNN: the ball of the {k} nearest samples, {negatives} of them invalid (Φ = {phi})."
  - name: b
    caption: >-
      (b) Elliptical-KNN: step {step} of 0–{last_step}, {negatives} invalid of {k} (Φ = {phi}); the
      ellipse follows the gap between the walls.
  - name: c
    step: 0
    zoom: steps
    caption: "(c) KNN, enlarged: {negatives} negative, {positives} positive charges."
  - name: d
    zoom: steps
    caption: "(d) Elliptical-KNN, enlarged: {negatives} negative, {positives} positive charges."
