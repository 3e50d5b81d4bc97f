#!/usr/bin/python3
"""Plots the triaxial curves of a results directory (the CSV files `triaxial --out DIR` writes):
q against eps_1 and eps_v against eps_1, one line per confining pressure, in MPa and %.

usage: plot_triaxial.py RESULTS_DIR OUT.png [--title TEXT]
Run with the system python (Debian's python3-matplotlib).
"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], rows[1:]
    cols = {h: [float(r[i]) for r in data] for i, h in enumerate(header)}
    return cols


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    results, out = argv[1], argv[2]
    title = argv[argv.index("--title") + 1] if "--title" in argv else os.path.basename(results)
    files = sorted(glob.glob(os.path.join(results, "s3_*kPa.csv")))
    if not files:
        print(f"plot_triaxial: no s3_*kPa.csv files in {results}", file=sys.stderr)
        return 2
    fig, (ax_q, ax_v) = plt.subplots(1, 2, figsize=(10, 4))
    for f in files:
        c = read(f)
        label = "sigma_3 = %.1f MPa" % (c["sigma_3_Pa"][0] / 1e6)
        e1 = [100 * e for e in c["eps_1"]]
        ax_q.plot(e1, [q / 1e6 for q in c["q_Pa"]], label=label, lw=1)
        ax_v.plot(e1, [100 * v for v in c["eps_v"]], lw=1)
    ax_q.set_xlabel("axial strain eps_1 (%)")
    ax_q.set_ylabel("deviator stress q (MPa)")
    ax_q.legend(fontsize=8)
    ax_v.set_xlabel("axial strain eps_1 (%)")
    ax_v.set_ylabel("volumetric strain eps_v (%, compression +)")
    for ax in (ax_q, ax_v):
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
