# The paper's benchmark: its six problems (dividing walls and random rectangles in R^4, R^8 and
# R^16) at its time limits (DW 0.3 / 0.6 / 1.0 s, RR 1.2 / 3.0 / 5.0 s, the scenes' own), 100
# runs each, run N with seed N (RR cycling its ten instances). Beside EIT* and FDIT* the OMPL
# baselines this build has; about 80 minutes on two cores with -j 2:
#   build/fdit bench bench/paper.yaml -j 2 --plots out/bench/paper-plots
# Format: bench/README.md. Table I with its ablations is bench/table1.yaml.
name: paper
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
  - fdit
  - aitstar
  - abitstar
  - bitstar
