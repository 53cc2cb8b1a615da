# An enclosure in R^4: the goal in a box with one small opening (issue 11's other kinds of problem).
name: enclosure-r4
description: The goal inside a box [0.5, 0.9]^4 with walls 0.05 thick and one opening 0.16 wide in its face at x1 = 0.9, away from the start, so the way in goes round the box.
dimension: 4
bounds: [0.0, 1.0]
start: [0.15, 0.15, 0.15, 0.15]
goal:
  state: [0.7, 0.7, 0.7, 0.7]
  tolerance: 0.001
resolution: 0.001
time_limit: 2.0
obstacles:
  - label: box face 0 lower
    span: {0: [0.5, 0.55], 1: [0.5, 0.9], 2: [0.5, 0.9], 3: [0.5, 0.9]}
  - label: box face 0 upper
    span: {0: [0.85, 0.9], 1: [0.5, 0.9], 2: [0.5, 0.9], 3: [0.5, 0.9]}
  - label: box face 1 lower
    span: {0: [0.5, 0.9], 1: [0.5, 0.55], 2: [0.5, 0.9], 3: [0.5, 0.9]}
  - label: box face 1 upper (below the opening on axis 0)
    span: {0: [0.5, 0.62], 1: [0.85, 0.9], 2: [0.5, 0.9], 3: [0.5, 0.9]}
  - label: box face 1 upper (above the opening on axis 0)
    span: {0: [0.78, 0.9], 1: [0.85, 0.9], 2: [0.5, 0.9], 3: [0.5, 0.9]}
  - label: box face 1 upper (below the opening on axis 2)
    span: {0: [0.5, 0.9], 1: [0.85, 0.9], 2: [0.5, 0.62], 3: [0.5, 0.9]}
  - label: box face 1 upper (above the opening on axis 2)
    span: {0: [0.5, 0.9], 1: [0.85, 0.9], 2: [0.78, 0.9], 3: [0.5, 0.9]}
  - label: box face 1 upper (below the opening on axis 3)
    span: {0: [0.5, 0.9], 1: [0.85, 0.9], 2: [0.5, 0.9], 3: [0.5, 0.62]}
  - label: box face 1 upper (above the opening on axis 3)
    span: {0: [0.5, 0.9], 1: [0.85, 0.9], 2: [0.5, 0.9], 3: [0.78, 0.9]}
  - label: box face 2 lower
    span: {0: [0.5, 0.9], 1: [0.5, 0.9], 2: [0.5, 0.55], 3: [0.5, 0.9]}
  - label: box face 2 upper
    span: {0: [0.5, 0.9], 1: [0.5, 0.9], 2: [0.85, 0.9], 3: [0.5, 0.9]}
  - label: box face 3 lower
    span: {0: [0.5, 0.9], 1: [0.5, 0.9], 2: [0.5, 0.9], 3: [0.5, 0.55]}
  - label: box face 3 upper
    span: {0: [0.5, 0.9], 1: [0.5, 0.9], 2: [0.5, 0.9], 3: [0.85, 0.9]}
