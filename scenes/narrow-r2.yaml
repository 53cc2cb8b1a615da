# A narrow passage in R^2: a wall with one small window (issue 11's other kinds of problem).
name: narrow-r2
description: One wall across axis 0 (x0 in [0.45, 0.55]) with one window, 0.04 wide on every other axis at its centre; start and goal on either side, level with each other and 0.3 below the window on axis 1.
dimension: 2
bounds: [0.0, 1.0]
start: [0.1, 0.2]
goal:
  state: [0.9, 0.2]
  tolerance: 0.001
resolution: 0.001
time_limit: 1.0
obstacles:
  - label: wall (below the opening on axis 1)
    span: {0: [0.45, 0.55], 1: [0.0, 0.48]}
  - label: wall (above the opening on axis 1)
    span: {0: [0.45, 0.55], 1: [0.52, 1.0]}
