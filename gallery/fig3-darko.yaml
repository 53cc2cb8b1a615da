# Fig. 3's search-area progression on the paper's flagship task, the DARKO arm, in 3D: the
# query with the most refinement steps of one pinned FDIT* run, at its ball step, a middle
# step and the chosen step, side by side over one legend. Every mark is a configuration's tool
# point (the carried box's centre): the charges (blue valid, red invalid, sized by |F_i| on the
# 2D figures' log scale), the resultant as the tool's motion along F by forward kinematics, and
# the search area as the tool points of configurations on the step's ellipsoid boundary.
#
# The run: the user's run of issue 19 (seed 4, 10 batches, full detail for the charge sets).
figure: fig3-darko
title: "Fig. 3 on the DARKO arm: one query's search area step by step, in 3D"
caption: >-
  The refinement of one neighbour query of FDIT* on the DARKO shelf task (darko-shelf, seed
  {seed}, {batches} batches): query {query} at vertex {vertex} in batch {query_batch}, k = {k},
  {query_steps} steps with step {chosen} chosen; Φ goes from {ball_phi} at the ball to
  {chosen_phi} at the chosen step. The robot stands at the vertex's configuration; each charge
  sits at the tool point of its configuration, the orange cloud is where the tool would be on
  the step's ellipsoid in joint space, the green arrow where the force would move the tool.
run:
  scene: ../scenes/darko-shelf.yaml
  planner: fdit
  seed: 4
  batches: 10
panels:
  - name: row
    kind: render3d
    pick: most-steps
    row: true
    steps: ball,middle,chosen
    size: 760x640
    caption: >-
      (a) the ball (step 0), (b) a middle step, (c) the chosen step {chosen}; query {query},
      Φ {ball_phi} → {chosen_phi}.
