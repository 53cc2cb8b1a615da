# A 2D narrow corridor for the paper's Fig. 3 (search-area progression). The corridor is
# 0.1 wide, about two sample spacings after two batches of 200, so a vertex at its mouth
# has roughly half of its k nearest neighbours inside the walls.
name: corridor-2d
description: Two gray wall blocks leave one corridor; start and goal lie diagonally on either side.
dimension: 2
bounds: [0.0, 1.0]
start: [0.1, 0.15]
goal:
  state: [0.9, 0.85]
  tolerance: 0.001
resolution: 0.001
time_limit: 1.0
generators:
  - type: corridor
    wall: [0.35, 0.65]
    corridor_centre: 0.5
    corridor_width: 0.1
