#!/usr/bin/env python3
"""Searches FDIT* runs on corridor-2d for a query that tells the story of the paper's Fig. 3.

The paper's panels: (a) the initial ball with about half of the k charges negative (6 of 12),
(b) an ellipse with fewer (4 of 14), (c) the final ellipse with almost none (1 of 12). This
plans runs over seeds and batch sizes (fdit plan --batches, so every run repeats exactly),
reads each query's refinement steps from the trace and ranks the queries whose invalid share
falls from about 1/2 through an intermediate step to below phi_max. The best candidates are
printed with the run and query to pin in gallery/fig3.yaml; the counts the figure shows are
whatever that trace says.

  python3 gallery/tools/search_fig3.py --fdit build/fdit [--seeds 1-20] [--sizes 20,30,50,100]
"""

import argparse
import concurrent.futures
import json
import os
import subprocess
import tempfile

PAPER_PHI = (6 / 12, 4 / 14, 1 / 12)


def plan(fdit, scene, size, batches, seed, folder):
    trace = os.path.join(folder, f"s{seed}-n{size}-b{batches}.jsonl")
    cmd = [fdit, "plan", "--scene", scene, "--planner", "fdit", "--seed", str(seed),
           "--batches", str(batches), "--time", "60", "--set", f"samples_per_batch={size}",
           "--trace", trace]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return trace


def candidates(trace, phi_max, near, near_weight):
    """(score, query record) for each query whose steps tell the story; lower is better."""
    found = []
    with open(trace) as f:
        for line in f:
            if '"type":"query"' not in line[:30]:
                continue
            q = json.loads(line)
            steps = q["steps"]
            phis = [s["phi"] for s in steps]
            if len(steps) < 3 or phis[-1] >= phi_max:
                continue  # needs a ball, an intermediate ellipse and a converged last step
            if any(b >= a for a, b in zip(phis, phis[1:])):
                continue  # the share must fall at every step
            middle = phis[len(phis) // 2]
            score = (abs(phis[0] - PAPER_PHI[0]) + abs(middle - PAPER_PHI[1]) +
                     abs(phis[-1] - PAPER_PHI[2]) + 0.01 * abs(q["k"] - 12) +
                     0.05 * (len(steps) - 3))
            if near:
                score += near_weight * sum((c - n) ** 2 for c, n in zip(q["centre"], near)) ** 0.5
            found.append((score, q))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fdit", default="build/fdit")
    ap.add_argument("--scene", default="scenes/corridor-2d.yaml")
    ap.add_argument("--seeds", default="1-30", help="a range a-b")
    ap.add_argument("--sizes", default="20,30,50,100", help="samples_per_batch values")
    ap.add_argument("--batches", type=int, default=3)
    ap.add_argument("--phi-max", type=float, default=0.1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--show", type=int, default=8)
    ap.add_argument("--near", default="0.5,0.5",
                    help="prefer query vertices near this point (the corridor's centre); '' for none")
    ap.add_argument("--near-weight", type=float, default=0.5)
    a = ap.parse_args()
    lo, hi = (int(x) for x in a.seeds.split("-"))
    sizes = [int(s) for s in a.sizes.split(",")]
    near = [float(x) for x in a.near.split(",")] if a.near else None
    runs = [(size, seed) for size in sizes for seed in range(lo, hi + 1)]
    results = []
    with tempfile.TemporaryDirectory() as folder, \
            concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        traces = pool.map(lambda r: (r, plan(a.fdit, a.scene, r[0], a.batches, r[1], folder)),
                          runs)
        for (size, seed), trace in traces:
            for score, q in candidates(trace, a.phi_max, near, a.near_weight):
                results.append((score, size, seed, q))
            os.remove(trace)
    results.sort(key=lambda r: r[0])
    print(f"{len(results)} queries tell the story in {len(runs)} runs; the best:")
    for score, size, seed, q in results[:a.show]:
        counts = " -> ".join(f"{s['negatives']}/{s['negatives'] + s['positives']}"
                             for s in q["steps"])
        centre = ", ".join(f"{c:.3f}" for c in q["centre"])
        print(f"  score {score:.3f}  samples_per_batch {size} seed {seed}: query {q['query']} "
              f"(batch {q['batch']}, vertex at ({centre}), k {q['k']}): negatives {counts}")


if __name__ == "__main__":
    main()
