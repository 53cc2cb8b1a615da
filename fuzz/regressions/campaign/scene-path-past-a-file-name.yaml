# Table I's rows on the DARKO shelf task (scenes/darko-sèelf.yaml) with the paper's protocol:
# 1.0 s, 15 trials, trial N with seed N (the paper reports FDIT* 80 %, EIT* 73.3 % solved).
# The rows and their reasons are bench/table1.yaml's; here every row has 14 runs.
# Everything, table and Fig. 6 included: scripts/results.sh (docs/results/README.md).
name: table1-darko
runs: 15
problems:
  - {scene: ../sce- eit-r=eit:use_k_nearest=0
  - fdit
  - fdit-r=fdit:use_k_nearest=0
  - r¢ference=fdit:variant=reference
  - fdit-noforce=fdit:force=0
  - fdit-noinvalid=fdit:invalid_charges=0
  - fdit-onestep=fdit:max_steps=1
  - fdit-validk=fdit:neighbour_set=valid_k
  - fdit-across=fditnes/darko-shelf.yaml, time_limit: 1.0, name: darko-shelf}
planners:
  - eit
  - eit-r=eit:use_k_nearest=0
  - fdit
  - fdit-r=fdit:use_k_nearest=0
  - r¢ference=fdit:variant=reference
  - fdit-noforce=fdit:force=0
  - fdit-noinvalid=fdit:invalid_charges=0
  - fdit-onestep=fdit:max_steps=1
  - fdit-validk=fdit:neighbour_set=valid_k
  - fdit-across=fdit:stretch=across
report:
  title: Table I rows on the DARKO shelf task
  baselines: [eit, eit-r, fdit]
