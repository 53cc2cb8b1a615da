# A narrow passage in R^4: a wall with one small window (issue 11's other kinds of problem).
name: narrow-r4
description: One wall across axis 0 (x0 in [0.45, 0.55]) with one window, 0.16 wide on every other axis at its centre; start and goal on either side, level with each other and 0.3 below the window on axis 1.
dimension: 4
bounds: [0.0, 1.0]
start: [0.1, 0.2, 0.5, 0.5]
goal:
  state: [0.9, 0.2, 0.5, 0.5]
  tolerance: 0.001
resolution: 0.001
time_limit: 2.0
obstacles:
  - label: wall (below the opening on axis 1)
    span: {0: [0.45, 0.55], 1: [0.0, 0.42]}
  - label: wall (above the opening on axis 1)
    span: {0: [0.45, 0.55], 1: [0.58, 1.0]}
  - label: wall (below the opening on axis 2)
    span: {0: [0.45, 0.55], 2: [0.0, 0.42]}
  - label: wall (above the opening on axis 2)
    span: {0: [0.45, 0.55], 2: [0.58, 1.0]}
  - label: wall (below the opening on axis 3)
    span: {0: [0.45, 0.55], 3: [0.0, 0.42]}
  - label: wall (above the opening on axis 3)
    span: {0: [0.45, 0.55], 3: [0.58, 1.0]}
