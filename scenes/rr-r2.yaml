# Random rectangles (the paper's Fig. 5b) in R^2: ten instances, `--instance 1..10`.
name: rr-r2
description: 35 random boxes, sides 0.1-0.2 along axes 0 and 1, spanning the other axes (paper Fig. 5b).
dimension: 2
bounds: [0.0, 1.0]
start: [0.4, 0.4]
goal:
  state: [0.9, 0.9]
  tolerance: 0.001
resolution: 0.001
time_limit: 1.2  # the paper's limit for RR-R4
generators:
  - type: random_rectangles
    count: 35
    side: [0.1, 0.2]
    seed: 1        # instance i uses seed i
    instances: 10
