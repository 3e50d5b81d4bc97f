#!/usr/bin/env python3
"""Per level: the time of one CTC test (one run, strength only, one engine thread) and of one
calibration evaluation (the main job's five runs on a reused specimen), from runs.csv of
configs/studies/level_times_s27.yaml. Prints a markdown table; no new run.

    python3 reports/bench/levels_s27/times.py [runs.csv]
"""
import csv
import os
import statistics
import sys

path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "runs.csv")
rows = [r for r in csv.DictReader(open(path)) if r["ok"] == "1"]
levels = []
for r in rows:
    if r["level"] not in levels:
        levels.append(r["level"])
stats = {}
for lv in levels:
    rs = [r for r in rows if r["level"] == lv]
    seeds = sorted({r["seed"] for r in rs})
    gen = statistics.mean(float(next(r for r in rs if r["seed"] == s)["generation_s"]) for s in seeds)
    runs = statistics.mean(sum(float(r["wall_s"]) for r in rs if r["seed"] == s) for s in seeds)
    per_test = statistics.mean(float(r["wall_s"]) for r in rs)
    at08 = statistics.mean(float(r["wall_s"]) for r in rs if abs(float(r["sigma_3_Pa"]) - 8e5) < 1)
    balls = statistics.mean(int(r["balls"]) for r in rs)
    stats[lv] = (balls, gen, per_test, at08, runs, len(seeds))
ref = stats["standard"]
print("| level | balls | specimen generation (s) | one CTC test, mean of the 5 pressures (s) | at 0.8 MPa (s) "
      "| one evaluation: 5 runs, specimen reused (s) | with its generation (s) | speed-up per evaluation | per set |")
print("|---|---|---|---|---|---|---|---|---|")
for lv in levels:
    b, g, t, t8, e, n = stats[lv]
    print(f"| {lv} | {b:,.0f} | {g:.2f} | {t:.2f} | {t8:.2f} | {e:.2f} | {e + g:.2f} | "
          f"{ref[4] / e:.1f}x | {(ref[4] + ref[1]) / (e + g):.1f}x |")
