# The paper's Fig. 4 from one FDIT* run on the DARKO shelf task: the scenery, then the start,
# a transition and the goal configuration, and the whole solution path as ghosts.
#
# The run: seed 4, 40 batches of 200 samples. With the paper's 1 s, FDIT* solved this scene
# in 6 of seeds 1-10 here (fdit plan --scene scenes/darko-shelf.yaml --planner fdit --seed S);
# with 40 batches (0.8 s for seed 4 here) 7 of seeds 1-12 solve and seeds 1-3 do not, so seed
# 4 is the first that does and the recipe pins it. The counts and costs in the captions are
# read from the trace. Summary detail: the 3D panels need the samples and solutions, not the
# charge sets, which make a full trace of this run seven times larger (38.5 MB, not 5.5 MB).
figure: fig4
title: "Fig. 4: the DARKO shelf task (darko-shelf), drawn from one FDIT* run"
caption: >-
  A DARKO-like mobile manipulator (a base driving along the shelf and a 7-DoF arm) carries the
  gray container from the pallet into a slot 10 mm wider than it (±5 mm a side) between two
  larger containers on the shelf. Every configuration is read from the trace of one FDIT* run
  (fdit plan --seed 4 --batches 40); the scene is the one the trace embeds.
run:
  scene: ../scenes/darko-shelf.yaml
  planner: fdit
  seed: 4
  batches: 40
  detail: summary
defaults:
  size: 800x600
panels:
  - name: a
    kind: render3d
    config: start
    caption: >-
      (a) Simulation scenery: shelf, containers, pallet and the robot at its start. The run
      (seed {seed}, {batches} batches) drew {samples} samples, {invalid} of them in collision,
      and found {solutions} solutions.
  - name: b
    kind: render3d
    config: start
    frame: robot
    camera: "orbit:-120,25"
    caption: >-
      (b) Start configuration: the container just lifted off the pallet.
  - name: c
    kind: render3d
    config: transition
    frame: robot
    caption: >-
      (c) Transition configuration: halfway along the run's last solution (solution
      {solution} of {solutions}, cost {cost}, found in batch {solution_batch}) by joint-space
      length.
  - name: d
    kind: render3d
    config: goal
    frame: robot
    camera: "orbit:-50,30"
    caption: >-
      (d) Goal configuration: the container entering the ±5 mm slot between the two large
      containers.
  - name: path
    kind: render3d
    config: path
    ghosts: 16
    frame: robot
    camera: "orbit:-75,40"
    caption: >-
      The whole path of solution {solution} ({waypoints} waypoints, cost {cost}) as
      translucent ghosts at evenly spaced points along it, teal at the start to purple at the
      goal, with the container centre's trail in magenta.
