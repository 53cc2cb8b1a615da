# An enclosure in R^2: the goal in a box with one small opening (issue 11's other kinds of problem).
name: enclosure-r2
description: The goal inside a box [0.5, 0.9]^2 with walls 0.05 thick and one opening 0.06 wide in its face at x1 = 0.9, away from the start, so the way in goes round the box.
dimension: 2
bounds: [0.0, 1.0]
start: [0.15, 0.15]
goal:
  state: [0.7, 0.7]
  tolerance: 0.001
resolution: 0.001
time_limit: 1.0
obstacles:
  - label: box face 0 lower
    span: {0: [0.5, 0.55], 1: [0.5, 0.9]}
  - label: box face 0 upper
    span: {0: [0.85, 0.9], 1: [0.5, 0.9]}
  - label: box face 1 lower
    span: {0: [0.5, 0.9], 1: [0.5, 0.55]}
  - label: box face 1 upper (below the opening on axis 0)
    span: {0: [0.5, 0.67], 1: [0.85, 0.9]}
  - label: box face 1 upper (above the opening on axis 0)
    span: {0: [0.73, 0.9], 1: [0.85, 0.9]}
