#!/usr/bin/env python3
"""calib's speed-up over `standard` per set and per calibration evaluation, from runs.csv.

A fidelity study's time per set is the specimen's generation plus every run; a calibration
reuses the specimen across evaluations (its key has no fitted parameter), so its evaluation
costs the runs alone. Prints both speed-ups for each check of calib against its own standard
reference. Usage (from the repository root): python3 reports/fidelity/levels/evaluation_speedup.py
"""
import collections
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKS = [  # folder, the point it checks
    ("wall_friction/confirm_table1", "Table 1 (seeds 49-96)"),
    ("wall_friction/confirm_fitted", "session 21's fit (seeds 49-96)"),
    ("wall_friction/confirm_mu03", "mu 0.3, bond E* 1 MPa (seeds 49-96)"),
    ("fitted_s24", "the main job's fit"),
    ("groupA_s24", "group A's fit, group A's scene"),
    ("groupAparams_onB_s25", "group A's fit, group B's scene"),
    ("fitted_noloops_s26", "the main job's fit, no loops (its own evaluation)"),
]


def per_set(path):
    """(level) -> (seeds, mean generation s per set, mean run s per set)."""
    runs = collections.defaultdict(float)
    gen = collections.defaultdict(dict)
    for r in csv.DictReader(open(path)):
        runs[r["level"]] += float(r["wall_s"])
        gen[r["level"]][r["seed"]] = float(r["generation_s"])
    out = {}
    for level, g in gen.items():
        n = len(g)
        out[level] = (n, sum(g.values()) / n, runs[level] / n)
    return out


print("| point | reference s per set (generation + runs) | calib s per set | speed-up per set "
      "| speed-up per evaluation (runs only) |")
print("|---|---|---|---|---|")
for folder, point in CHECKS:
    s = per_set(os.path.join(HERE, folder, "runs.csv"))
    (nr, gr, rr), (nc, gc, rc) = s["standard"], s["calib"]
    print(f"| {point} | {gr:.1f} + {rr:.1f} ({nr} seeds) | {gc:.2f} + {rc:.2f} ({nc} seeds) "
          f"| {(gr + rr) / (gc + rc):.1f}x | {rr / rc:.1f}x |")
