# Table I with its ablations (issue 11, part 2): the paper's six problems (dividing walls and
# random rectangles in R^4, R^8 and R^16) at its time limits (the scenes' own: DW 0.3 / 0.6 /
# 1.0 s, RR 1.2 / 3.0 / 5.0 s). Run N has seed N (RR cycling its ten instances). The runs are
# listed run-major and, within a run number and a problem, row after row (runList in
# src/fdit/bench/campaign.cpp), so machine-load drift reaches every row alike.
#
# Rows: EIT* and FDIT* (paper reading) with k-nearest (k) and r-nearest (r) neighbours, and
# `reference` (the authors' code, point by point: docs/design.md, "The authors' code"), 100
# runs each as in the paper; then single-mechanism ablations of `fdit` (paper, k), 20 runs each:
#   fdit-noforce    force=0: every step uses the ball, no force direction.
#   fdit-noinvalid  invalid_charges=0: no negative charges, so Φ is always 0 and nothing refines.
#   fdit-onestep    max_steps=1: the loop of Alg. 1 off, one force-shaped step after the ball and
#                   no iteration (still only while Φ ≥ phi_max). max_steps=0 would never shape a
#                   metric at all, which is what force=0 already measures, so the honest "loop
#                   off" is one step: the force stays, its repetition goes.
#   fdit-validk     neighbour_set=valid_k: the k nearest valid samples under the kept metric.
#   fdit-across     stretch=across: the reciprocal axes, short along the force.
# The DARKO shelf task (the paper's protocol, 1.0 s, 15 trials) is bench/table1-darko.yaml.
# Everything, table and Fig. 6 included: scripts/results.sh (docs/results/README.md).
name: table1
runs: 100
problems:
  - ../scenes/dw-r4.yaml
  - ../scenes/dw-r8.yaml
  - ../scenes/dw-r16.yaml
  - ../scenes/rr-r4.yaml
  - ../scenes/rr-r8.yaml
  - ../scenes/rr-r16.yaml
planners:
  - eit
  - eit-r=eit:use_k_nearest=0
  - fdit
  - fdit-r=fdit:use_k_nearest=0
  - reference=fdit:variant=reference
  - {label: fdit-noforce, planner: fdit, parameters: {force: 0}, runs: 20}
  - {label: fdit-noinvalid, planner: fdit, parameters: {invalid_charges: 0}, runs: 20}
  - {label: fdit-onestep, planner: fdit, parameters: {max_steps: 1}, runs: 20}
  - {label: fdit-validk, planner: fdit, parameters: {neighbour_set: valid_k}, runs: 20}
  - {label: fdit-across, planner: fdit, parameters: {stretch: across}, runs: 20}
report:
  title: Table I with ablations
  baselines: [eit, eit-r, fdit]
