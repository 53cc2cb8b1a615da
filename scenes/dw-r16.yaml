# Dividing walls with gaps (the paper's Fig. 5a, PDT geometry) in R^16.
name: dw-r16
description: Three walls across axis 0 with six narrow gaps; start left, goal right (paper Fig. 5a).
dimension: 16
bounds: [0.0, 1.0]
start: [0.1, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
goal:
  state: [0.9, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
  tolerance: 0.001
resolution: 0.001
time_limit: 1.0  # the paper's limit for DW-R16
generators:
  - type: dividing_walls
