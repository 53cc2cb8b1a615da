# A first look: two of the paper's problems, EIT*, FDIT* as the paper reads it and the authors'
# variant, 5 runs each, at the paper's time limits. About 15 s on two cores:
#   build/fdit bench bench/quick.yaml -j 2        (runs: out/bench/quick.jsonl)
# Format: bench/README.md.
name: quick
runs: 5
problems:
  - ../scenes/dw-r4.yaml
  - ../scenes/rr-r4.yaml
planners:
  - eit
  - fdit
  - {label: fdit-ref, planner: fdit, parameters: {variant: reference}}
