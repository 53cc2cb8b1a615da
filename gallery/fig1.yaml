# The paper's Fig. 1: the mobile manipulator at the shelf. Drawn from the run Fig. 4 draws
# (the same spec, so the gallery plans it once): seed 4, the first seed that solves in 40
# batches (see fig4.yaml).
figure: fig1
title: "Fig. 1: the DARKO-like mobile manipulator during the container-shelf task"
caption: >-
  Mobile manipulator robot during the industry standardized (±5 mm) container-shelf
  arrangement task (Section VI-B).
run:
  scene: ../scenes/darko-shelf.yaml
  planner: fdit
  seed: 4
  batches: 40
  detail: summary
panels:
  - name: a
    kind: render3d
    config: goal
    camera: "orbit:-35,22"
    size: 1024x768
    caption: >-
      The goal configuration of one FDIT* run (seed {seed}, the first seed that solves in
      {batches} batches; path cost {cost}): the gray container placed between two larger ones
      on the shelf.
  - name: slot
    kind: render3d
    config: goal
    camera: slot
    size: 1024x768
    caption: >-
      The slot, seen from behind the shelf through a narrow lens: the container (0.30 m)
      entering the 0.31 m gap between the two large ones, 5 mm clear on either side.
