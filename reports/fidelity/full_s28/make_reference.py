#!/usr/bin/python3
"""Writes the `full` runs as a fidelity_study runs.csv, so that `fidelity_study --reference-csv`
can measure a level's errors against them (session 28).

Each run's failure values (q_f, eps_1 at q_f, sigma_1 and sigma_3 at q_f) are those of
`analyze`'s failure.csv, which picks the peak as fidelity_study does; steps, balls and wall time
come from the test's results.h5. Usage (from the repository root):

    /usr/bin/python3 reports/fidelity/full_s28/make_reference.py OUT.csv \
        SEED:failure.csv:results.h5[,results.h5...] ...
"""
import csv
import os
import sys

import h5py

HEADER = ("setting,level,seed,sigma_3_Pa,ok,q_f_Pa,eps_1f,sigma_3f_Pa,sigma_1f_Pa,G_Pa,loops,"
          "steps,balls,generation_s,wall_s,start_s,end_s,failure")


def tests_of(h5_files):
    out = {}
    for name in h5_files:
        with h5py.File(name, "r") as f:
            for t in f["tests"].values():
                if not int(t.attrs["ok"]):
                    continue  # a failed attempt that a later file reran
                out[round(float(t.attrs["sigma_3"]))] = {
                    "steps": int(t.attrs["steps"]),
                    "balls": int(t.attrs["balls"]), "wall_s": float(t.attrs["wall_seconds"])}
    return out


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    lines = [HEADER]
    for spec in argv[2:]:
        seed, failure_csv, h5s = spec.split(":")
        tests = tests_of(h5s.split(","))
        with open(failure_csv) as fh:
            rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
        for r in rows:
            s3 = round(float(r["sigma_3_target_Pa"]))
            t = tests.get(s3)
            if r["peak_found"] != "1" or t is None:
                sys.exit(f"{failure_csv}: the test at {s3} Pa has no peak or did not end ok")
            lines.append(",".join(str(v) for v in [
                "full", "full", seed, s3, 1, r["q_f_Pa"], r["eps_1_f"], r["sigma_3_f_Pa"],
                r["sigma_1_f_Pa"], "nan", 0, t["steps"], t["balls"], "nan", t["wall_s"], 0, 0,
                ""]))
    with open(argv[1] + ".tmp", "w") as out:
        out.write("\n".join(lines) + "\n")
    os.replace(argv[1] + ".tmp", argv[1])


if __name__ == "__main__":
    main(sys.argv)
