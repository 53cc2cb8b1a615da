import sys
import pandas as pd   # Debian: python3-pandas

tables = sys.argv[1] if len(sys.argv) > 1 else "out/corridor-csv"   # fdit trace export --csv
run = pd.read_csv(f"{tables}/run.csv").iloc[0]
queries = pd.read_csv(f"{tables}/queries.csv")
steps = pd.read_csv(f"{tables}/steps.csv")
charges = pd.read_csv(f"{tables}/charges.csv")
print(run.planner, "seed", run.seed, len(queries), "queries", len(steps), "steps")
print(steps.groupby("step").phi.mean())                  # the invalid share at each step
print(queries.steps.value_counts().sort_index())         # how many steps the queries took
print(charges.groupby("sign").distance.median())         # how far negatives and positives lie
